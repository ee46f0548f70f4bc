// Plans a probe's path past one organ built in code and prints the cost.
#include <cstdio>

#include <mirsplan/mirsplan.h>

int main() {
  using mirsplan::Vec3;
  // The organ: the hull of a 60 x 40 x 30 mm block's corners, stiffness 2.
  mirsplan::PartSpec block;
  for (int i = 0; i < 8; ++i)
    block.points.push_back(Vec3(i & 1 ? 30 : -30, i & 2 ? 20 : -20, i & 4 ? 15 : -15));
  mirsplan::ObjectSpec liver;
  liver.name = "liver";
  liver.stiffness = 2.0;
  liver.parts.push_back(block);
  mirsplan::SceneSpec spec;
  spec.name = "one-organ";
  spec.objects.push_back(liver);
  const mirsplan::Scene scene = mirsplan::Scene::build(spec);

  // Through the trocar above the organ to a target below it.
  mirsplan::PlanRequest request;
  request.entry_point = Vec3(0, 0, 80);
  request.start = Vec3(0, 0, 60);
  request.goal = Vec3(10, 0, -40);
  request.bounding_box = {Vec3(-80, -80, -60), Vec3(80, 80, 80)};
  request.degree = 4;
  request.steps = 50;

  const mirsplan::PlanResult result = mirsplan::plan(scene, request);
  std::printf("cost %.17g (initial %.17g), %ld evaluations, feasible: %s\n", result.cost,
              result.initial_cost, result.evaluations, result.feasible ? "yes" : "no");
  return result.status == mirsplan::PlanStatus::succeeded ? 0 : 1;
}
