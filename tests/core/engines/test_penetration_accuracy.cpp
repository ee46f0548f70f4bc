// The engines against the exact reference (the hull of the Minkowski
// difference by qhull) on a few hundred seeded random poses of prism probes:
// random ellipsoids, cubes, thin slabs and point balls, each probed separated,
// touching, shallow, deep and through, plus the paper-like case that showed
// libccd's EPA wrong: a 3000-point sphere of 30 mm and a decagonal prism of
// r = 1 mm pushed 5 mm in along 60 random radii.
//
// "exact" must match the reference to 1e-6 mm on every pose. The libccd
// baselines are not held to that; what is asserted about them is what holds
// by construction (see each test), and that they are no worse than the
// figures docs/engines.md quotes.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/penetration.h>
#include <mirsplan/probe.h>
#include <mirsplan/reference_depth.h>
#include <mirsplan/scene.h>

#include "tests/support/point_clouds.h"

namespace mirsplan {
namespace {

constexpr double kExactTolerance = 1e-6;  // mm

// The figures of docs/engines.md, as bounds a little above them (mm): a change that
// makes an engine worse than documented fails here.
constexpr double kExactMaxError = 1e-11;  // quoted: 1.2e-13 (other compilers round differently)
constexpr double kCcdEpaMaxError = 7.0;   // quoted: 6.8 (6.80901)
constexpr double kCcdMprMaxError = 40.0;  // quoted: 38 (38.3521)
// On the 60 sphere poses: how many are off by more than 1e-3 mm, and the worst.
constexpr int kCcdEpaSphereOff = 12;         // quoted: 12 of 60
constexpr double kCcdEpaSphereWorst = 1.9;   // quoted: 1.8 (1.80455)
constexpr int kCcdMprSphereOff = 0;          // quoted: 0 of 60
constexpr double kCcdMprSphereWorst = 1e-5;  // quoted: 6.94498e-06

Part make_part(const std::vector<Vec3>& points) {
  SceneSpec spec;
  spec.name = "accuracy";
  ObjectSpec object;
  object.name = "part";
  object.parts.push_back(PartSpec{points});
  spec.objects.push_back(object);
  return Scene::build(spec).objects()[0].parts[0];
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
  Vec3 direction() {
    std::normal_distribution<double> normal;
    for (;;) {
      const Vec3 d(normal(engine_), normal(engine_), normal(engine_));
      if (d.norm() > 1e-6) return d.normalized();
    }
  }
  Eigen::Matrix3d rotation() {
    std::normal_distribution<double> normal;
    Eigen::Quaterniond q(normal(engine_), normal(engine_), normal(engine_), normal(engine_));
    return q.normalized().toRotationMatrix();
  }
  // A unit vector at an angle in [0, max_angle] from `axis`.
  Vec3 tilted(const Vec3& axis, double max_angle) {
    Vec3 side = direction();
    side = (side - side.dot(axis) * axis).normalized();
    const double angle = uniform(0.0, max_angle);
    return (std::cos(angle) * axis + std::sin(angle) * side).normalized();
  }

 private:
  std::mt19937_64 engine_;
};

std::vector<Vec3> ellipsoid(Random& rng) {
  const int n = rng.integer(200, 500);
  const Vec3 axes(rng.uniform(4, 25), rng.uniform(4, 25), rng.uniform(4, 25));
  const Eigen::Matrix3d rotation = rng.rotation();
  const Vec3 center(rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(-30, 30));
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i)
    points.push_back(center + rotation * rng.direction().cwiseProduct(axes));
  return points;
}

// A rotated box with half sizes `half`: its corners and, sometimes, random
// points on its faces (coplanar to rounding: degenerate on purpose).
std::vector<Vec3> box(Random& rng, const Vec3& half) {
  const Eigen::Matrix3d rotation = rng.rotation();
  const Vec3 center(rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(-30, 30));
  std::vector<Vec3> local;
  for (int i = 0; i < 8; ++i)
    local.emplace_back(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(),
                       i & 4 ? half.z() : -half.z());
  const int face_points = rng.integer(0, 1) ? 40 : 0;
  for (int i = 0; i < face_points; ++i) {
    Vec3 p(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    p[rng.integer(0, 2)] = rng.integer(0, 1) ? 1.0 : -1.0;
    local.push_back(p.cwiseProduct(half));
  }
  std::vector<Vec3> points;
  for (const Vec3& p : local) points.push_back(center + rotation * p);
  return points;
}

std::vector<Vec3> cube(Random& rng) {
  const double h = rng.uniform(3, 15);
  return box(rng, Vec3(h, h, h));
}

std::vector<Vec3> slab(Random& rng) {
  return box(rng, Vec3(rng.uniform(5, 20), rng.uniform(5, 20), rng.uniform(0.25, 1.0)));
}

std::vector<Vec3> point_ball(Random& rng) {
  const int n = rng.integer(100, 300);
  const double radius = rng.uniform(5, 20);
  const Vec3 center(rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(-30, 30));
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i)
    points.push_back(center + radius * std::cbrt(rng.uniform(0, 1)) * rng.direction());
  return points;
}

using test::fibonacci_sphere;

enum class Category { separated, touching, shallow, deep, through, sphere };
constexpr Category kCategories[] = {Category::separated, Category::touching, Category::shallow,
                                    Category::deep,      Category::through,  Category::sphere};

const char* category_name(Category c) {
  switch (c) {
    case Category::separated:
      return "separated";
    case Category::touching:
      return "touching";
    case Category::shallow:
      return "shallow";
    case Category::deep:
      return "deep";
    case Category::through:
      return "through";
    case Category::sphere:
      return "sphere";
  }
  return "?";
}

struct Pose {
  Category category;
  int part;
  ProbeSpec spec;
  Vec3 entry, tip;
};

struct Pool {
  std::vector<std::string> part_kinds;
  std::vector<Part> parts;
  std::vector<Pose> poses;
  std::vector<double> reference;
  std::vector<Vec3> reference_normal;
};

std::string describe(const Pool& pool, const Pose& pose) {
  char text[400];
  std::snprintf(text, sizeof text,
                "%s pose, part %d (%s, %zu hull vertices), prism sides %d r %.17g, "
                "entry (%.17g, %.17g, %.17g), tip (%.17g, %.17g, %.17g)",
                category_name(pose.category), pose.part, pool.part_kinds[pose.part].c_str(),
                pool.parts[pose.part].hull.vertices().size(), pose.spec.sides, pose.spec.radius,
                pose.entry.x(), pose.entry.y(), pose.entry.z(), pose.tip.x(), pose.tip.y(),
                pose.tip.z());
  return text;
}

ProbeSpec random_prism(Random& rng) {
  static const int sides[] = {10, 10, 10, 3, 6, 16};
  return ProbeSpec{ProbeShape::prism, sides[rng.integer(0, 5)], rng.uniform(1, 3)};
}

// A random point of a random hull facet, and the facet's outward normal.
void facet_point(Random& rng, const Part& part, Vec3* point, Vec3* normal) {
  const auto& facets = part.hull.facets();
  const HullFacet& f = facets[rng.integer(0, static_cast<int>(facets.size()) - 1)];
  const auto& v = part.hull.vertices();
  const double s = std::sqrt(rng.uniform(0, 1));
  const double t = rng.uniform(0, 1);
  *point = (1 - s) * v[f.vertices[0]] + s * (1 - t) * v[f.vertices[1]] + s * t * v[f.vertices[2]];
  *normal = f.normal;
}

Pose random_pose(Random& rng, const Pool& pool, int part_index, Category category) {
  const Part& part = pool.parts[part_index];
  Pose pose{category, part_index, random_prism(rng), Vec3::Zero(), Vec3::Zero()};
  const double r = pose.spec.radius;
  const double length = rng.uniform(30, 100);
  if (category == Category::through) {
    const Vec3 axis = rng.direction();
    Vec3 side = rng.direction();
    side = (side - side.dot(axis) * axis).normalized();
    const Vec3 centre = part.center + rng.uniform(0, 0.4) * part.radius * side;
    pose.entry = centre - (part.radius + 20) * axis;
    pose.tip = centre + (part.radius + 5) * axis;
    return pose;
  }
  Vec3 p, n;
  facet_point(rng, part, &p, &n);
  Vec3 axis;  // entry -> tip, into the part
  switch (category) {
    case Category::separated:
      // Every point of the probe lies at least `gap` outside the facet's
      // plane (the cap spans at most r, the body rises away from the plane).
      axis = rng.tilted(-n, 60 * M_PI / 180);
      pose.tip = p + (r + rng.uniform(0.05, 5)) * n;
      break;
    case Category::touching:
      // The cap lies in the facet's plane: the probe touches, PD = 0.
      axis = -n;
      pose.tip = p;
      break;
    case Category::shallow:
      axis = rng.tilted(-n, 30 * M_PI / 180);
      pose.tip = p - rng.uniform(0.01, 1.0) * n;
      break;
    default:  // deep
      axis = rng.tilted(-n, 45 * M_PI / 180);
      pose.tip = p - rng.uniform(2.0, 8.0) * n;
      break;
  }
  pose.entry = pose.tip - length * axis;
  return pose;
}

const Pool& pool() {
  static const Pool pool = [] {
    const auto start = std::chrono::steady_clock::now();
    Pool pool;
    Random rng(20240611);
    auto add = [&](const char* kind, const std::vector<Vec3>& points) {
      pool.part_kinds.push_back(kind);
      pool.parts.push_back(make_part(points));
    };
    for (int i = 0; i < 8; ++i) add("ellipsoid", ellipsoid(rng));
    for (int i = 0; i < 6; ++i) add("cube", cube(rng));
    for (int i = 0; i < 5; ++i) add("slab", slab(rng));
    for (int i = 0; i < 5; ++i) add("point ball", point_ball(rng));
    const int random_parts = static_cast<int>(pool.parts.size());
    for (int part = 0; part < random_parts; ++part)
      for (Category c : {Category::separated, Category::touching, Category::shallow, Category::deep,
                         Category::through})
        for (int k = 0; k < 3; ++k) pool.poses.push_back(random_pose(rng, pool, part, c));

    // The original measurement: 3000 points on a 30 mm sphere, a decagonal
    // prism of r = 1 mm along 60 random radii, its tip 5 mm inside.
    const Vec3 centre(0, 0, 0);
    add("sphere 3000", fibonacci_sphere(3000, 30.0, centre));
    const int sphere = static_cast<int>(pool.parts.size()) - 1;
    for (int k = 0; k < 60; ++k) {
      const Vec3 d = rng.direction();
      pool.poses.push_back(Pose{Category::sphere, sphere, ProbeSpec{ProbeShape::prism, 10, 1.0},
                                centre + 80.0 * d, centre + 25.0 * d});
    }

    const auto reference = make_engine("reference");
    for (const Pose& pose : pool.poses) {
      const PenetrationResult r = reference->penetration_depth(
          ProbePose(pose.spec, pose.entry, pose.tip), pool.parts[pose.part]);
      pool.reference.push_back(r.depth);
      pool.reference_normal.push_back(r.normal);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "accuracy pool: " << pool.parts.size() << " parts, " << pool.poses.size()
              << " poses, reference in " << seconds << " s\n";
    return pool;
  }();
  return pool;
}

struct Measurement {
  std::vector<PenetrationResult> results;
  std::vector<double> error;  // |PD - reference|
  double max_error = 0.0;
  std::map<Category, double> max_error_by_category;
  std::size_t worst = 0;
};

Measurement measure(const std::string& engine_name) {
  const Pool& p = pool();
  const auto engine = make_engine(engine_name);
  Measurement m;
  for (std::size_t i = 0; i < p.poses.size(); ++i) {
    const Pose& pose = p.poses[i];
    const PenetrationResult r =
        engine->penetration_depth(ProbePose(pose.spec, pose.entry, pose.tip), p.parts[pose.part]);
    const double error = std::abs(r.depth - p.reference[i]);
    m.results.push_back(r);
    m.error.push_back(error);
    if (error > m.max_error || i == 0) m.max_error = error, m.worst = i;
    double& by_category = m.max_error_by_category[pose.category];
    by_category = std::max(by_category, error);
  }
  return m;
}

// The line docs/engines.md quotes, to stdout and into the test's XML properties.
void report(const std::string& engine_name, const Measurement& m) {
  std::ostringstream line;
  line << "engine " << engine_name << ": max |PD - reference| = " << m.max_error << " mm over "
       << m.results.size() << " poses";
  std::cout << line.str() << "\n";
  ::testing::Test::RecordProperty("summary_" + engine_name, line.str());
  std::ostringstream detail;
  detail << "  by category:";
  for (Category c : kCategories)
    detail << " " << category_name(c) << " "
           << (m.max_error_by_category.count(c) ? m.max_error_by_category.at(c) : 0.0);
  detail << "; worst: " << describe(pool(), pool().poses[m.worst]) << ", reference "
         << pool().reference[m.worst] << ", got " << m.results[m.worst].depth;
  std::cout << detail.str() << "\n";
}

TEST(PenetrationAccuracy, PosesCoverEveryCategory) {
  const Pool& p = pool();
  std::map<Category, int> poses, penetrating;
  for (std::size_t i = 0; i < p.poses.size(); ++i) {
    ++poses[p.poses[i].category];
    if (p.reference[i] > kExactTolerance) ++penetrating[p.poses[i].category];
  }
  EXPECT_GE(p.poses.size(), 300u);
  for (Category c : kCategories) {
    std::cout << "  " << category_name(c) << ": " << poses[c] << " poses, " << penetrating[c]
              << " penetrating\n";
    EXPECT_GE(poses[c], 60) << category_name(c);
  }
  // Separated and touching poses are built to have PD = 0; the others mostly penetrate.
  EXPECT_EQ(penetrating[Category::separated], 0);
  EXPECT_EQ(penetrating[Category::touching], 0);
  EXPECT_GE(penetrating[Category::shallow], poses[Category::shallow] * 9 / 10);
  EXPECT_EQ(penetrating[Category::deep], poses[Category::deep]);
  EXPECT_GE(penetrating[Category::through], poses[Category::through] * 9 / 10);
  EXPECT_EQ(penetrating[Category::sphere], poses[Category::sphere]);
}

TEST(PenetrationAccuracy, ExactMatchesTheReference) {
  const Pool& p = pool();
  const Measurement m = measure("exact");
  report("exact", m);
  EXPECT_LE(m.max_error, kExactMaxError);
  for (std::size_t i = 0; i < p.poses.size(); ++i) {
    EXPECT_LE(m.error[i], kExactTolerance) << describe(p, p.poses[i]) << ": reference "
                                           << p.reference[i] << ", exact " << m.results[i].depth;
    if (p.poses[i].category == Category::separated) {
      EXPECT_EQ(m.results[i].depth, 0.0) << describe(p, p.poses[i]);
    }
    if (p.poses[i].category == Category::touching) {
      EXPECT_LT(m.results[i].depth, kExactTolerance) << describe(p, p.poses[i]);
    }
  }
}

TEST(PenetrationAccuracy, ExactNormalSeparates) {
  // Moving the probe by PD (and 1e-5 mm more) along the exact engine's normal
  // leaves it disjoint from the part, by the reference.
  const Pool& p = pool();
  const Measurement m = measure("exact");
  const auto reference = make_engine("reference");
  int checked = 0;
  for (std::size_t i = 0; i < p.poses.size(); ++i) {
    if (p.reference[i] <= 1e-3) continue;
    const Pose& pose = p.poses[i];
    const Vec3 move = (m.results[i].depth + 1e-5) * m.results[i].normal;
    const ProbePose moved(pose.spec, pose.entry + move, pose.tip + move);
    EXPECT_EQ(reference->penetration_depth(moved, p.parts[pose.part]).depth, 0.0)
        << describe(p, pose) << ", normal " << m.results[i].normal.transpose();
    ++checked;
  }
  EXPECT_GE(checked, 200);
}

TEST(PenetrationAccuracy, CcdEpaAgainstTheReference) {
  const Pool& p = pool();
  const Measurement m = measure("ccd-epa");
  report("ccd-epa", m);
  EXPECT_LE(m.max_error, kCcdEpaMaxError) << "worse than docs/engines.md's figure";
  for (std::size_t i = 0; i < p.poses.size(); ++i) {
    const Pose& pose = p.poses[i];
    // libccd's GJK decides separation correctly: 0 when apart.
    if (pose.category == Category::separated) {
      EXPECT_EQ(m.results[i].depth, 0.0) << describe(p, pose);
      EXPECT_FALSE(m.results[i].intersecting) << describe(p, pose);
    }
    // And it sees every clear overlap.
    if (p.reference[i] > 1e-3) {
      EXPECT_TRUE(m.results[i].intersecting) << describe(p, pose);
    }
    // Its polytope is built from points of D and encloses the origin, so the
    // distance to its nearest point never exceeds the distance to D's
    // boundary: libccd's EPA errs by stopping short, never beyond PD.
    EXPECT_LE(m.results[i].depth, p.reference[i] + 1e-6) << describe(p, pose);
  }
}

TEST(PenetrationAccuracy, CcdMprAgainstTheReference) {
  const Pool& p = pool();
  const Measurement m = measure("ccd-mpr");
  report("ccd-mpr", m);
  EXPECT_LE(m.max_error, kCcdMprMaxError) << "worse than docs/engines.md's figure";
  for (std::size_t i = 0; i < p.poses.size(); ++i) {
    const Pose& pose = p.poses[i];
    if (pose.category == Category::separated) {
      EXPECT_EQ(m.results[i].depth, 0.0) << describe(p, pose);
      EXPECT_FALSE(m.results[i].intersecting) << describe(p, pose);
    }
    if (p.reference[i] > 1e-3) {
      EXPECT_TRUE(m.results[i].intersecting) << describe(p, pose);
    }
    // MPR stops on a portal triangle whose plane (unit normal n) lies within
    // mpr_tolerance of D's support h_D(n), and reports the origin's distance
    // to that triangle: >= the distance to its plane >= h_D(n) - tolerance
    // >= PD - tolerance, as PD = min over n of h_D(n). It overshoots instead:
    // its depth is measured along the ray from the centres, not the minimum.
    if (m.results[i].intersecting) {
      EXPECT_GE(m.results[i].depth, p.reference[i] - 1e-5) << describe(p, pose);
    }
  }
}

TEST(PenetrationAccuracy, CylinderAndCapsuleBetweenPrisms) {
  // The reference handles polytopes only, but PD grows with the probe: A ⊂ A'
  // gives A ⊖ B ⊂ A' ⊖ B, so the origin is no deeper in the smaller. A
  // 32-gon of circumradius r lies inside the cylinder of radius r, which lies
  // inside the 32-gon of circumradius r / cos(π/32); the capsule lies between
  // the inner 32-gon and the outer one lengthened by r at both ends.
  const Pool& p = pool();
  const auto exact = make_engine("exact");
  const auto reference = make_engine("reference");
  constexpr int kSides = 32;
  const double grow = 1.0 / std::cos(M_PI / kSides);
  int checked = 0;
  double widest = 0.0;
  for (std::size_t i = 0; i < p.poses.size(); i += 5) {
    const Pose& pose = p.poses[i];
    if (pose.category == Category::sphere) continue;  // a 3000-vertex hull: slow for the reference
    const Part& part = p.parts[pose.part];
    const double r = pose.spec.radius;
    const Vec3 a = (pose.tip - pose.entry).normalized();
    const ProbeSpec inner{ProbeShape::prism, kSides, r}, outer{ProbeShape::prism, kSides, r * grow};
    const double low =
        reference->penetration_depth(ProbePose(inner, pose.entry, pose.tip), part).depth;
    const double high =
        reference->penetration_depth(ProbePose(outer, pose.entry, pose.tip), part).depth;
    const double high_capsule =
        reference->penetration_depth(ProbePose(outer, pose.entry - r * a, pose.tip + r * a), part)
            .depth;
    const double cylinder =
        exact
            ->penetration_depth(ProbePose({ProbeShape::cylinder, 10, r}, pose.entry, pose.tip),
                                part)
            .depth;
    const double capsule =
        exact
            ->penetration_depth(ProbePose({ProbeShape::capsule, 10, r}, pose.entry, pose.tip), part)
            .depth;
    SCOPED_TRACE(describe(p, pose));
    EXPECT_GE(cylinder, low - kExactTolerance);
    EXPECT_LE(cylinder, high + kExactTolerance);
    EXPECT_GE(capsule, low - kExactTolerance);
    EXPECT_LE(capsule, high_capsule + kExactTolerance);
    EXPECT_GE(capsule, cylinder - kExactTolerance);  // the capsule holds the cylinder
    widest = std::max(widest, high - low);
    ++checked;
  }
  std::cout << "cylinder and capsule bracketed by 32-gon prisms on " << checked
            << " poses; widest cylinder bracket " << widest << " mm\n";
  EXPECT_GE(checked, 60);
}

TEST(PenetrationAccuracy, SampledSphereSixtyPoses) {
  const Pool& p = pool();
  std::vector<std::size_t> sphere;
  for (std::size_t i = 0; i < p.poses.size(); ++i)
    if (p.poses[i].category == Category::sphere) sphere.push_back(i);
  ASSERT_EQ(sphere.size(), 60u);
  for (const char* name : {"exact", "ccd-epa", "ccd-mpr"}) {
    const auto engine = make_engine(name);
    int off = 0;
    double worst = 0.0;
    for (std::size_t i : sphere) {
      const Pose& pose = p.poses[i];
      const double depth =
          engine->penetration_depth(ProbePose(pose.spec, pose.entry, pose.tip), p.parts[pose.part])
              .depth;
      const double error = std::abs(depth - p.reference[i]);
      if (error > 1e-3) ++off;
      worst = std::max(worst, error);
      EXPECT_NEAR(p.reference[i], 5.0, 0.05) << describe(p, pose);
      if (std::string(name) == "exact") {
        EXPECT_LE(error, kExactTolerance) << describe(p, pose) << ": reference " << p.reference[i];
      }
    }
    std::ostringstream line;
    line << "sphere (3000 points, r 30 mm; decagonal prism r 1 mm, 5 mm deep): engine " << name
         << " off by > 1e-3 mm on " << off << " of " << sphere.size() << " poses, worst " << worst
         << " mm";
    std::cout << line.str() << "\n";
    ::testing::Test::RecordProperty(std::string("sphere_") + name, line.str());
    if (std::string(name) == "exact") {
      EXPECT_EQ(off, 0);
    } else if (std::string(name) == "ccd-epa") {
      EXPECT_LE(off, kCcdEpaSphereOff) << "worse than docs/engines.md's figure";
      EXPECT_LE(worst, kCcdEpaSphereWorst) << "worse than docs/engines.md's figure";
    } else {
      EXPECT_LE(off, kCcdMprSphereOff) << "worse than docs/engines.md's figure";
      EXPECT_LE(worst, kCcdMprSphereWorst) << "worse than docs/engines.md's figure";
    }
  }
}

}  // namespace
}  // namespace mirsplan
