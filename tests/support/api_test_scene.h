// Small scenes for the api tests: axis-aligned cubes given by their corners.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>
#include <mirsplan/scene.h>

namespace mirsplan::api::test {

// The 8 corners of the cube [lo, hi]^3 shifted by `offset`.
inline std::vector<Vec3> cube_corners(const Vec3& offset, double size) {
  std::vector<Vec3> points;
  for (int i = 0; i < 8; ++i) {
    points.push_back(offset + size * Vec3((i & 1) ? 1 : 0, (i & 2) ? 1 : 0, (i & 4) ? 1 : 0));
  }
  return points;
}

// "liver": one cube [0,10]^3; "kidney": two cubes x in [20,30] and [20,25] x [0,5]^2 (two parts).
// Bounds [0,30] x [0,10] x [0,10].
inline SceneSpec cube_scene_spec() {
  SceneSpec spec;
  spec.name = "cubes";
  ObjectSpec liver;
  liver.name = "liver";
  liver.stiffness = 2.0;
  liver.parts.push_back({cube_corners(Vec3(0, 0, 0), 10)});
  ObjectSpec kidney;
  kidney.name = "kidney";
  kidney.stiffness = 5.0;
  kidney.max_penetration = 1.5;
  kidney.parts.push_back({cube_corners(Vec3(20, 0, 0), 10)});
  kidney.parts.push_back({cube_corners(Vec3(20, 0, 0), 5)});
  spec.objects = {liver, kidney};
  return spec;
}

inline Scene cube_scene() { return Scene::build(cube_scene_spec()); }

// The errors of the ValidationError that `f` throws (a test failure if it throws none).
template <typename F>
std::vector<FieldError> validation_errors(F&& f) {
  try {
    f();
  } catch (const ValidationError& e) {
    return e.errors();
  }
  ADD_FAILURE() << "no ValidationError was thrown";
  return {};
}

// Whether `errors` has one at exactly `pointer` whose message contains `part`.
inline ::testing::AssertionResult has_error(const std::vector<FieldError>& errors,
                                            const std::string& pointer, const std::string& part) {
  for (const FieldError& e : errors) {
    if (e.pointer == pointer && e.message.find(part) != std::string::npos)
      return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "no error at \"" << pointer << "\" containing \"" << part << "\"; got:\n"
         << format_errors(errors);
}

}  // namespace mirsplan::api::test
