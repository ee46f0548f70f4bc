// A test suite that plans on the synthetic abdomen once per optimiser (the
// parameter is the method's name): the abdomen and its scene are built once
// for the whole suite, and each test asks for a small request.
#pragma once

#include <gtest/gtest.h>

#include <mirsplan/planner.h>
#include <mirsplan/synthetic_scene.h>

namespace mirsplan::test {

class SyntheticAbdomenPlans : public ::testing::TestWithParam<const char*> {
 protected:
  static void SetUpTestSuite() {
    abdomen_ = new SyntheticAbdomen(make_synthetic_abdomen({}));
    scene_ = new Scene(Scene::build(abdomen_->scene));
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete abdomen_;
    scene_ = nullptr;
    abdomen_ = nullptr;
  }
  // The abdomen's request cut to 30 steps, for the method under test.
  static PlanRequest request(long evaluations) {
    PlanRequest r = abdomen_->request;
    r.steps = 30;
    r.optimizer.method = GetParam();
    r.optimizer.max_evaluations = evaluations;
    return r;
  }

  inline static SyntheticAbdomen* abdomen_ = nullptr;
  inline static Scene* scene_ = nullptr;
};

}  // namespace mirsplan::test
