// The scene the request harnesses parse against, built once: two organs of
// cubes, bounds [0,30] x [0,10] x [0,10] (the api tests' cube scene).
#pragma once

#include <mirsplan/api/documents.h>

namespace mirsplan::fuzz {

inline const Scene& fixed_scene() {
  static const Scene scene = api::build_scene(api::parse_scene(api::parse_json_text(R"({
    "name": "cubes",
    "objects": [
      {"name": "liver", "stiffness": 2,
       "points": [[0,0,0],[10,0,0],[0,10,0],[10,10,0],[0,0,10],[10,0,10],[0,10,10],[10,10,10]]},
      {"name": "kidney", "stiffness": 5, "max_penetration": 1.5, "parts": [
        {"points": [[20,0,0],[30,0,0],[20,10,0],[30,10,0],[20,0,10],[30,0,10],[20,10,10],[30,10,10]]},
        {"points": [[20,0,0],[25,0,0],[20,5,0],[25,5,0],[20,0,5],[25,0,5],[20,5,5],[25,5,5]]}]}
    ]})")));
  return scene;
}

}  // namespace mirsplan::fuzz
