#include "synthetic/anatomy.h"

#include <Eigen/Geometry>

namespace mirsplan::synthetic {
namespace {

Mat3 euler_degrees(const Vec3& xyz) {
  const double d = kPi / 180.0;
  return (Eigen::AngleAxisd(xyz.z() * d, Vec3::UnitZ()) *
          Eigen::AngleAxisd(xyz.y() * d, Vec3::UnitY()) *
          Eigen::AngleAxisd(xyz.x() * d, Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace

const std::vector<OrganTemplate>& anatomy() {
  static const std::vector<OrganTemplate> organs = {
      {"liver",
       2.0,
       6.0,
       6,
       {{{-70, 290, 10}, {75, 50, 65}, {0, 0, -10}},   // right lobe
        {{25, 305, 35}, {60, 28, 40}, {0, 0, 15}},     // left lobe
        {{-20, 285, -25}, {35, 35, 40}, {0, 0, 0}}}},  // caudate lobe
      {"gallbladder", 1.5, 2.0, 9, {{{-60, 243, 50}, {15, 38, 15}, {35, 0, 10}}}},
      {"stomach",
       1.0,
       4.0,
       5,
       {{{65, 285, 25}, {40, 45, 35}, {0, 0, -20}},    // fundus and body
        {{20, 248, 55}, {45, 22, 25}, {0, 0, -20}}}},  // antrum
      {"spleen", 4.0, 3.0, 7, {{{112, 283, -45}, {22, 55, 35}, {0, 0, -25}}}},
      {"pancreas",
       4.0,
       3.0,
       4,
       {{{-25, 212, 0}, {24, 28, 20}, {0, 0, 0}},      // head
        {{50, 226, -12}, {60, 15, 15}, {0, 0, 15}}}},  // body and tail
      {"kidney_left", 3.0, 3.0, 0, {{{75, 192, -55}, {28, 55, 24}, {0, 20, -12}}}},
      {"kidney_right", 3.0, 3.0, 8, {{{-75, 180, -55}, {28, 55, 24}, {0, -20, 12}}}},
      {"small_intestine",
       0.5,
       -1,
       2,
       {{{40, 150, 40}, {60, 50, 40}, {0, 0, 20}},      // jejunum
        {{-30, 110, 35}, {55, 50, 40}, {0, 0, -15}},    // ileum
        {{-45, 198, 12}, {14, 40, 16}, {0, 0, -10}}}},  // duodenum
      {"large_intestine",
       0.8,
       -1,
       3,
       {{{-105, 140, 10}, {25, 80, 25}, {0, 0, 5}},    // caecum, ascending colon
        {{0, 215, 70}, {110, 20, 20}, {0, 0, 0}},      // transverse colon
        {{105, 135, -5}, {22, 85, 22}, {0, 0, -5}}}},  // descending colon
      {"aorta",
       5.0,
       0.0,
       1,
       {{{10, 200, -75}, {11, 130, 11}, {0, 0, 0}},  // abdominal aorta
        {{-8, 55, -68}, {9, 42, 9}, {0, 0, -25}}}},  // right common iliac
  };
  return organs;
}

Organ make_anatomical_organ(const OrganTemplate& t, Rng& rng) {
  Organ organ;
  organ.name = t.name;
  organ.stiffness = t.stiffness;
  if (t.max_penetration >= 0) organ.max_penetration = t.max_penetration;
  for (const LobeTemplate& lt : t.lobes) {
    Lobe lobe;
    lobe.rotation = small_rotation(rng, 10.0) * euler_degrees(lt.euler);
    for (int k = 0; k < 3; ++k) {
      lobe.centre[k] = lt.centre[k] + uniform(rng, -4.0, 4.0);
      lobe.semi_axes[k] = lt.semi_axes[k] * uniform(rng, 0.92, 1.08);
    }
    organ.lobes.push_back(lobe);
  }
  return organ;
}

}  // namespace mirsplan::synthetic
