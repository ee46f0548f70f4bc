// A deterministic synthetic abdomen (synthetic_scene.h). Organs are unions of
// ellipsoidal lobes, each lobe one convex part sampled on its surface. The ten
// named organs sit roughly where they do in the HuBMAP male abdomen (frame:
// +x patient left, +y cranial, +z anterior, mm); more organs are generic ones
// on a grid around that block, so that density stays constant as K grows.
// The request approaches the left kidney from the anterior wall through the
// bowel, choosing its port like the HuBMAP requests: from a grid of candidates.
#include <mirsplan/synthetic_scene.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace mirsplan {
namespace {

using Rng = std::mt19937_64;
using Mat3 = Eigen::Matrix3d;

constexpr double kPi = 3.14159265358979323846;
constexpr int kMinOrgans = 2;
constexpr int kMaxOrgans = 1000;
constexpr int kMinLobePoints = 10;      // well above the 4 a hull needs
constexpr double kWallAboveOrgans = 16; // mm: start (15 mm in) stays above every organ
constexpr double kTrocarDepth = 15;     // start = entry + 15 mm towards the goal
constexpr double kGoalClearance = 3;    // goal this far outside the target's surface
constexpr double kCellSize = 140;       // generic organs: x-y pitch of the grid (mm)
constexpr double kAbdomenTop = 90;      // the named organs' anterior extent: the wall is never lower

// ---------------------------------------------------------------------------
// Portable randomness: the engine's output is fixed by the standard, the
// distributions are not, so doubles are made here.

double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

Vec3 random_unit_vector(Rng& rng) {
  const double z = uniform(rng, -1.0, 1.0);
  const double phi = uniform(rng, 0.0, 2.0 * kPi);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

// Uniform over rotations (Shoemake's unit quaternion from three uniforms).
Mat3 random_rotation(Rng& rng) {
  const double u1 = uniform01(rng), u2 = uniform01(rng), u3 = uniform01(rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2),
                             b * std::sin(2 * kPi * u3), b * std::cos(2 * kPi * u3));
  return q.normalized().toRotationMatrix();
}

Mat3 small_rotation(Rng& rng, double max_degrees) {
  const Vec3 axis = random_unit_vector(rng);
  const double angle = uniform(rng, -max_degrees, max_degrees) * kPi / 180.0;
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

Mat3 euler_degrees(const Vec3& xyz) {
  const double d = kPi / 180.0;
  return (Eigen::AngleAxisd(xyz.z() * d, Vec3::UnitZ()) *
          Eigen::AngleAxisd(xyz.y() * d, Vec3::UnitY()) *
          Eigen::AngleAxisd(xyz.x() * d, Vec3::UnitX()))
      .toRotationMatrix();
}

// Like the HuBMAP scene: coordinates to 0.01 mm.
double round_cents(double x) { return std::round(x * 100.0) / 100.0; }
Vec3 round_cents(const Vec3& p) {
  return Vec3(round_cents(p.x()), round_cents(p.y()), round_cents(p.z()));
}

// ---------------------------------------------------------------------------
// Lobes: ellipsoids, one convex part each.

struct Lobe {
  Vec3 centre = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();  // columns: the lobe's axes in the world frame
  Vec3 semi_axes = Vec3::Ones();
};

// sum (q_k / (s_k + grow))^2 in the lobe's frame: <= 1 inside. Growing the
// axes gives an approximate clearance of `grow` mm; outside with grow >= 0 is
// always outside the lobe, and so outside the hull of its surface points.
double ellipsoid_level(const Lobe& lobe, const Vec3& p, double grow = 0.0) {
  const Vec3 q = lobe.rotation.transpose() * (p - lobe.centre);
  return (q.array() / (lobe.semi_axes.array() + grow)).square().sum();
}

// Half the lobe's axis-aligned extent along each world axis.
Vec3 half_extent(const Lobe& lobe) {
  const Mat3 scaled = lobe.rotation * lobe.semi_axes.asDiagonal();
  return scaled.rowwise().norm();
}

double bounding_radius(const Lobe& lobe) { return lobe.semi_axes.maxCoeff(); }

// The surface point whose outward normal is `normal` (unit).
Vec3 surface_point_with_normal(const Lobe& lobe, const Vec3& normal) {
  const Vec3 n = lobe.rotation.transpose() * normal;
  const Vec3 s2 = lobe.semi_axes.array().square();
  const Vec3 q = s2.cwiseProduct(n) / std::sqrt(s2.dot(n.cwiseProduct(n)));
  return lobe.centre + lobe.rotation * q;
}

// Surface area (Knud Thomsen's approximation, within about 1 %): shares the
// organ's points between its lobes.
double surface_area(const Lobe& lobe) {
  const double p = 1.6075;
  const Vec3 s = lobe.semi_axes;
  const double ab = std::pow(s.x() * s.y(), p), ac = std::pow(s.x() * s.z(), p),
               bc = std::pow(s.y() * s.z(), p);
  return 4.0 * kPi * std::pow((ab + ac + bc) / 3.0, 1.0 / p);
}

// A Fibonacci sphere (an even spread) under a random spin, with a little
// jitter so that the points are in general position, mapped onto the lobe.
std::vector<Vec3> sample_surface(const Lobe& lobe, int count, Rng& rng) {
  const Mat3 spin = random_rotation(rng);
  const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> points;
  points.reserve(count);
  for (int k = 0; k < count; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0 + uniform(rng, -0.3, 0.3)) / count;
    const double phi = golden_angle * k + uniform(rng, -0.2, 0.2);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Vec3 unit = spin * Vec3(r * std::cos(phi), r * std::sin(phi), z);
    points.push_back(round_cents(lobe.centre + lobe.rotation * lobe.semi_axes.cwiseProduct(unit)));
  }
  return points;
}

// `total` points shared by area, cumulatively rounded so that they add up.
std::vector<int> share_points(const std::vector<Lobe>& lobes, int total) {
  double area_sum = 0.0;
  for (const Lobe& lobe : lobes) area_sum += surface_area(lobe);
  std::vector<int> counts;
  double cumulative = 0.0;
  long given = 0;
  for (const Lobe& lobe : lobes) {
    cumulative += surface_area(lobe) / area_sum;
    const long upto = std::lround(cumulative * total);
    counts.push_back(std::max<int>(kMinLobePoints, static_cast<int>(upto - given)));
    given = upto;
  }
  return counts;
}

// ---------------------------------------------------------------------------
// Organs.

struct Organ {
  std::string name;
  double stiffness = 1.0;
  std::optional<double> max_penetration;
  std::vector<Lobe> lobes;
};

struct LobeTemplate {
  Vec3 centre, semi_axes, euler;  // euler: degrees about x, then y, then z
};

struct OrganTemplate {
  const char* name;
  double stiffness;
  double max_penetration;  // < 0: none
  int keep_rank;           // for K < 10, the K lowest ranks are kept
  std::vector<LobeTemplate> lobes;
};

constexpr int kTargetOrgan = 5;  // kidney_left

// Roughly the HuBMAP male abdomen (README table and bounds), with the stomach
// it lacks; the aorta is the vessel to avoid (max_penetration 0).
const std::vector<OrganTemplate>& anatomy() {
  static const std::vector<OrganTemplate> organs = {
      {"liver", 2.0, 6.0, 6,
       {{{-70, 290, 10}, {75, 50, 65}, {0, 0, -10}},      // right lobe
        {{25, 305, 35}, {60, 28, 40}, {0, 0, 15}},        // left lobe
        {{-20, 285, -25}, {35, 35, 40}, {0, 0, 0}}}},     // caudate lobe
      {"gallbladder", 1.5, 2.0, 9, {{{-60, 243, 50}, {15, 38, 15}, {35, 0, 10}}}},
      {"stomach", 1.0, 4.0, 5,
       {{{65, 285, 25}, {40, 45, 35}, {0, 0, -20}},       // fundus and body
        {{20, 248, 55}, {45, 22, 25}, {0, 0, -20}}}},     // antrum
      {"spleen", 4.0, 3.0, 7, {{{112, 283, -45}, {22, 55, 35}, {0, 0, -25}}}},
      {"pancreas", 4.0, 3.0, 4,
       {{{-25, 212, 0}, {24, 28, 20}, {0, 0, 0}},         // head
        {{50, 226, -12}, {60, 15, 15}, {0, 0, 15}}}},     // body and tail
      {"kidney_left", 3.0, 3.0, 0, {{{75, 192, -55}, {28, 55, 24}, {0, 20, -12}}}},
      {"kidney_right", 3.0, 3.0, 8, {{{-75, 180, -55}, {28, 55, 24}, {0, -20, 12}}}},
      {"small_intestine", 0.5, -1, 2,
       {{{40, 150, 40}, {60, 50, 40}, {0, 0, 20}},        // jejunum
        {{-30, 110, 35}, {55, 50, 40}, {0, 0, -15}},      // ileum
        {{-45, 198, 12}, {14, 40, 16}, {0, 0, -10}}}},    // duodenum
      {"large_intestine", 0.8, -1, 3,
       {{{-105, 140, 10}, {25, 80, 25}, {0, 0, 5}},       // caecum, ascending colon
        {{0, 215, 70}, {110, 20, 20}, {0, 0, 0}},         // transverse colon
        {{105, 135, -5}, {22, 85, 22}, {0, 0, -5}}}},     // descending colon
      {"aorta", 5.0, 0.0, 1,
       {{{10, 200, -75}, {11, 130, 11}, {0, 0, 0}},       // abdominal aorta
        {{-8, 55, -68}, {9, 42, 9}, {0, 0, -25}}}},       // right common iliac
  };
  return organs;
}

// The template with a little individual variation: every seed gives another
// patient, but the same layout.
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

// The generic organs' grid: columns of kCellSize in x-y around the named block
// (x in [-150, 150], y in [0, 350]), nearest first, two layers in z each. The
// organs spread sideways, not in depth, so the probe from the anterior wall
// meets about the same organs whatever K is.
struct Cell {
  double x, y, z;
};

std::vector<Cell> generic_cells(int count) {
  std::vector<std::pair<int, int>> columns;
  int reach = 2;
  while (static_cast<int>(columns.size()) * 2 < count) {
    columns.clear();
    for (int j = -reach; j <= reach; ++j)
      for (int i = -reach; i <= reach; ++i)
        if (std::abs(i) > 1 || std::abs(j) > 1) columns.emplace_back(i, j);  // outside the block
    reach += 2;
  }
  std::stable_sort(columns.begin(), columns.end(), [](const auto& a, const auto& b) {
    const int da = a.first * a.first + a.second * a.second;
    const int db = b.first * b.first + b.second * b.second;
    return da != db ? da < db : a < b;
  });
  std::vector<Cell> cells;
  for (int s = 0; s < count; ++s) {
    const auto& c = columns[s / 2];
    cells.push_back({kCellSize * c.first, 175.0 + kCellSize * c.second, s % 2 == 0 ? -50.0 : 40.0});
  }
  return cells;
}

// A generic organ: one lobe, or (every third) two or three overlapping ones,
// randomly oriented, kept below the named organs' top so the wall stays put.
Organ make_generic_organ(int index, const Cell& cell, double z_top, Rng& rng) {
  Organ organ;
  organ.name = "organ_" + std::to_string(index + 1);
  organ.stiffness = std::round(uniform(rng, 0.5, 4.0) * 10.0) / 10.0;
  if (uniform01(rng) >= 1.0 / 3.0) organ.max_penetration = std::round(uniform(rng, 2.0, 8.0) * 2.0) / 2.0;
  const int lobe_count = index % 3 == 0 ? 2 + static_cast<int>(rng() % 2) : 1;
  for (int l = 0; l < lobe_count; ++l) {
    Lobe lobe;
    lobe.rotation = random_rotation(rng);
    for (int k = 0; k < 3; ++k) lobe.semi_axes[k] = uniform(rng, l == 0 ? 18.0 : 15.0, l == 0 ? 40.0 : 32.0);
    if (l > 0) {
      const Lobe& previous = organ.lobes.back();
      lobe.centre = previous.centre + 0.7 * previous.semi_axes.mean() * random_unit_vector(rng);
    }
    organ.lobes.push_back(lobe);
  }
  Box bounds = Box::empty();
  for (const Lobe& lobe : organ.lobes) {
    bounds.extend(lobe.centre - half_extent(lobe));
    bounds.extend(lobe.centre + half_extent(lobe));
  }
  Vec3 shift = Vec3(cell.x + uniform(rng, -20, 20), cell.y + uniform(rng, -20, 20),
                    cell.z + uniform(rng, -10, 10)) - bounds.center();
  shift.z() = std::min(shift.z(), z_top - bounds.max.z());
  for (Lobe& lobe : organ.lobes) lobe.centre += shift;
  return organ;
}

ObjectSpec to_object(const Organ& organ, int points, Rng& rng) {
  ObjectSpec object;
  object.name = organ.name;
  object.stiffness = organ.stiffness;
  object.max_penetration = organ.max_penetration;
  const std::vector<int> counts = share_points(organ.lobes, points);
  for (std::size_t l = 0; l < organ.lobes.size(); ++l)
    object.parts.push_back(PartSpec{sample_surface(organ.lobes[l], counts[l], rng)});
  return object;
}

// ---------------------------------------------------------------------------
// The request: goal just outside the target, entry on the anterior wall.

struct LobeRef {
  const Lobe* lobe;
  int organ;
};

struct Approach {
  Vec3 entry, goal;
  int crossings = -1;
  double alignment = -2.0;  // cos(angle) between the goal's normal and the way in
};

bool inside_any(const std::vector<LobeRef>& lobes, const Vec3& p, double grow) {
  for (const LobeRef& ref : lobes)
    if (ellipsoid_level(*ref.lobe, p, grow) <= 1.0) return true;
  return false;
}

// Goals 3 mm out along normals within 40 degrees of anterior, clear of every lobe.
std::vector<std::pair<Vec3, Vec3>> goal_candidates(const Lobe& target, const std::vector<LobeRef>& lobes) {
  std::vector<std::pair<Vec3, Vec3>> goals;  // (goal, normal)
  for (int tilt = 0; tilt <= 40; tilt += 20) {
    for (int azimuth = 0; azimuth < (tilt == 0 ? 1 : 8); ++azimuth) {
      const double t = tilt * kPi / 180.0, a = azimuth * kPi / 4.0;
      const Vec3 normal(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t));
      const Vec3 goal = round_cents(surface_point_with_normal(target, normal) + kGoalClearance * normal);
      if (!inside_any(lobes, goal, 1.0)) goals.emplace_back(goal, normal);
    }
  }
  return goals;
}

double segment_distance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// How many organs other than the target the straight line start..goal goes
// well inside of; -1 when it comes near the vessel or enters the target.
int count_crossings(const Vec3& start, const Vec3& goal, const std::vector<LobeRef>& lobes,
                    const std::vector<Organ>& organs, int target, double probe_radius) {
  constexpr int kSamples = 100;
  std::vector<const LobeRef*> near;
  for (const LobeRef& ref : lobes)
    if (segment_distance(start, goal, ref.lobe->centre) <= bounding_radius(*ref.lobe) + probe_radius + 5.0)
      near.push_back(&ref);
  std::vector<bool> crossed(organs.size(), false);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 p = start + (goal - start) * (i / double(kSamples - 1));
    for (const LobeRef* ref : near) {
      const Organ& organ = organs[ref->organ];
      const bool vessel = organ.max_penetration && *organ.max_penetration == 0.0;
      if (vessel && ellipsoid_level(*ref->lobe, p, probe_radius + 3.0) <= 1.0) return -1;
      if (ref->organ == target && ellipsoid_level(*ref->lobe, p) <= 1.0) return -1;
      // 0.7: inside the lobe shrunk by 16 %, so inside the hull of its points too.
      if (ellipsoid_level(*ref->lobe, p) <= 0.7) crossed[ref->organ] = true;
    }
  }
  return static_cast<int>(std::count(crossed.begin(), crossed.end(), true));
}

// Candidate ports on a 10 mm grid of the wall around the goal: the line
// should cross up to three organs (a plan then has to curve to do better),
// miss the vessel, and meet the target's surface as squarely as it can.
Approach choose_approach(const std::vector<Organ>& organs, int target, double wall_z, double probe_radius) {
  std::vector<LobeRef> lobes;
  for (std::size_t o = 0; o < organs.size(); ++o)
    for (const Lobe& lobe : organs[o].lobes) lobes.push_back({&lobe, static_cast<int>(o)});
  const Lobe& target_lobe = organs[target].lobes.front();
  Approach best;
  for (const auto& [goal, normal] : goal_candidates(target_lobe, lobes)) {
    for (int j = -8; j <= 8; ++j) {
      for (int i = -8; i <= 8; ++i) {
        const Vec3 entry = round_cents(Vec3(goal.x() + 10.0 * i, goal.y() + 10.0 * j, wall_z));
        const Vec3 way_in = (entry - goal).normalized();
        const double alignment = way_in.dot(normal);
        if (alignment < std::cos(kPi / 4)) continue;
        const Vec3 start = entry - kTrocarDepth * way_in;
        const int crossings = std::min(3, count_crossings(start, goal, lobes, organs, target, probe_radius));
        if (crossings > best.crossings || (crossings == best.crossings && alignment > best.alignment + 1e-12))
          best = {entry, goal, crossings, alignment};
      }
    }
  }
  if (best.crossings >= 0) return best;
  // Nothing clear of the vessel: straight down onto the target's top.
  Vec3 goal = surface_point_with_normal(target_lobe, Vec3::UnitZ());
  do goal = round_cents(goal + Vec3(0, 0, 1)); while (inside_any(lobes, goal, 1.0));
  return {Vec3(goal.x(), goal.y(), wall_z), goal, 0, 1.0};
}

// ---------------------------------------------------------------------------
// Clutter: small soft bowel loops (one or two bent lobes each) packed around
// the straight way from the start to the goal, so that every way to the
// target crosses or skirts many of them. They keep clear of the start, the
// goal and the vessel, and their centres lie outside every lobe so far.

constexpr double kClutterReach = 45;   // mm from the straight line, at most
constexpr double kClutterClear = 6;    // mm around the start, the goal and the vessel
constexpr int kClutterTries = 400;     // placements tried per loop

Organ make_bowel_loop(int index, const Vec3& start, const Vec3& goal, Rng& rng) {
  Organ loop;
  loop.name = "bowel_loop_" + std::to_string(index + 1);
  loop.stiffness = std::round(uniform(rng, 0.3, 0.8) * 10.0) / 10.0;
  const Vec3 axis = (goal - start).normalized();
  const Vec3 side = axis.unitOrthogonal(), up = axis.cross(side);
  const double t = uniform(rng, 0.1, 0.9), angle = uniform(rng, 0.0, 2.0 * kPi);
  const double reach = kClutterReach * std::sqrt(uniform01(rng));  // even over the disc
  Lobe lobe;
  lobe.centre = start + t * (goal - start) + reach * (std::cos(angle) * side + std::sin(angle) * up);
  lobe.rotation = random_rotation(rng);
  lobe.semi_axes = Vec3(uniform(rng, 12, 20), uniform(rng, 6, 9), uniform(rng, 6, 9));
  loop.lobes.push_back(lobe);
  if (index % 2 == 1) {  // a bend: a second lobe off the first one's end
    Lobe bend = lobe;
    bend.rotation = small_rotation(rng, 60.0) * lobe.rotation;
    bend.centre = lobe.centre + 0.8 * lobe.semi_axes.x() * (lobe.rotation.col(0) + bend.rotation.col(0));
    loop.lobes.push_back(bend);
  }
  return loop;
}

bool loop_fits(const Organ& loop, const std::vector<Organ>& organs, const Vec3& start, const Vec3& goal,
               double wall_z, double probe_radius) {
  for (const Lobe& lobe : loop.lobes) {
    if (lobe.centre.z() + half_extent(lobe).z() > wall_z - kClutterClear) return false;
    const double clear = probe_radius + kClutterClear;
    if (ellipsoid_level(lobe, start, clear) <= 1.0 || ellipsoid_level(lobe, goal, clear) <= 1.0) return false;
    for (const Organ& organ : organs)
      for (const Lobe& other : organ.lobes) {
        const bool vessel = organ.max_penetration && *organ.max_penetration == 0.0;
        if (vessel && (lobe.centre - other.centre).norm() < bounding_radius(lobe) + bounding_radius(other) + clear)
          return false;
        if (ellipsoid_level(other, lobe.centre) <= 1.0) return false;
      }
  }
  return true;
}

std::vector<Organ> pack_clutter(int count, const std::vector<Organ>& organs, const Vec3& start,
                                const Vec3& goal, double wall_z, double probe_radius, Rng& rng) {
  std::vector<Organ> all = organs, loops;
  for (int i = 0; i < count; ++i) {
    for (int attempt = 0; attempt < kClutterTries; ++attempt) {
      Organ loop = make_bowel_loop(i, start, goal, rng);
      if (!loop_fits(loop, all, start, goal, wall_z, probe_radius)) continue;
      all.push_back(loop);
      loops.push_back(std::move(loop));
      break;
    }
  }
  return loops;
}

double top_of(const std::vector<Organ>& organs) {
  double top = -1e300;
  for (const Organ& organ : organs)
    for (const Lobe& lobe : organ.lobes) top = std::max(top, lobe.centre.z() + half_extent(lobe).z());
  return top;
}

}  // namespace

SyntheticAbdomen make_synthetic_abdomen(const SyntheticAbdomenOptions& options) {
  if (options.organs < kMinOrgans || options.organs > kMaxOrgans)
    throw std::invalid_argument("organs must be in [2, 1000]");
  if (options.points < kMinOrganPoints || options.points > kMaxOrganPoints)
    throw std::invalid_argument("points must be in [50, 1000000]");
  if (options.clutter < 0 || options.clutter > kMaxClutter)
    throw std::invalid_argument("clutter must be in [0, 200]");

  // One stream per organ slot: organ i is the same whatever K is.
  const int named = static_cast<int>(anatomy().size());
  Rng master(options.seed);
  std::vector<std::uint64_t> seeds(std::max(options.organs, named));
  for (auto& s : seeds) s = master();

  std::vector<Organ> organs;
  std::vector<Rng> streams;
  int target = -1;
  for (int i = 0; i < named; ++i) {
    if (anatomy()[i].keep_rank >= options.organs) continue;
    if (i == kTargetOrgan) target = static_cast<int>(organs.size());
    streams.emplace_back(seeds[i]);
    organs.push_back(make_anatomical_organ(anatomy()[i], streams.back()));
  }
  const double z_top = top_of(organs);
  const int generic = options.organs - static_cast<int>(organs.size());
  const std::vector<Cell> cells = generic_cells(generic);
  for (int s = 0; s < generic; ++s) {
    streams.emplace_back(seeds[named + s]);
    organs.push_back(make_generic_organ(named + s, cells[s], z_top, streams.back()));
  }

  SyntheticAbdomen result;
  result.scene.name = "synthetic-abdomen-s" + std::to_string(options.seed) + "-k" +
                      std::to_string(options.organs) + "-p" + std::to_string(options.points);
  if (options.clutter > 0) result.scene.name += "-c" + std::to_string(options.clutter);

  PlanRequest& request = result.request;
  // The wall stays put for every K (generic organs stay below z_top), and a
  // small subset (K < 10) still has the abdomen's depth.
  const double wall_z = round_cents(std::max(z_top, kAbdomenTop) + kWallAboveOrgans);
  const Approach approach = choose_approach(organs, target, wall_z, request.probe.radius);
  request.entry_point = approach.entry;
  request.goal = approach.goal;
  request.start = round_cents(approach.entry + kTrocarDepth * (approach.goal - approach.entry).normalized());

  // The loops come from a stream of their own, after the approach is chosen,
  // so the scene without clutter is unchanged and the port stays where it was.
  Rng clutter_rng(options.seed ^ 0x6A09E667F3BCC908ull);
  const int organs_without_clutter = static_cast<int>(organs.size());
  for (Organ& loop : pack_clutter(options.clutter, organs, request.start, request.goal, wall_z,
                                  request.probe.radius, clutter_rng)) {
    organs.push_back(std::move(loop));
    streams.emplace_back(clutter_rng());
  }
  Box bounds = Box::empty();
  for (std::size_t o = 0; o < organs.size(); ++o) {
    const bool loop = static_cast<int>(o) >= organs_without_clutter;
    const int points = loop ? std::max(kMinOrganPoints, options.points / 4) : options.points;
    result.scene.objects.push_back(to_object(organs[o], points, streams[o]));
    for (const PartSpec& part : result.scene.objects.back().parts)
      for (const Vec3& p : part.points) bounds.extend(p);
  }
  request.bounding_box = bounds.grown(kDefaultBoxMargin);
  request.bounding_box.extend(request.start);
  request.bounding_box.extend(request.goal);
  // Whole hundredths, like the points, so the written request reads cleanly.
  request.bounding_box.min = round_cents(request.bounding_box.min);
  request.bounding_box.max = round_cents(request.bounding_box.max);
  return result;
}

}  // namespace mirsplan
