// probe_body_distance (fidelity.h): the least signed distance to the organ
// over the probe body, by branch and bound on boxes in the probe's frame.
#include <algorithm>
#include <cmath>
#include <queue>
#include <vector>

#include <mirsplan/fidelity.h>

#include "geometry/probe_distance.h"

namespace mirsplan {
namespace {

// A box in the probe's frame: centre and half sizes along (axis, u, v).
struct Cell {
  Vec3 centre;  // (t, x, y): t along the axis from the entry point, x and y across it
  Vec3 half;
  double lower = 0;  // no point of the body in the cell is nearer the organ than this
  bool operator>(const Cell& other) const { return lower > other.lower; }
};

// Past this many cells the best value found stands (its error then exceeds
// the tolerance); HuBMAP's hardest pose needs a few thousand.
constexpr int kMaxCells = 200000;

double box_distance(const Box& b, const Vec3& p) {
  return (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0).norm();
}

}  // namespace

double probe_body_distance(const ProbePose& pose, const SurfaceDistance& organ, double tolerance,
                           double cutoff) {
  const double r = pose.radius();
  const Box& body = pose.bounds();
  const Vec3 gap = (organ.bounds().min - body.max).cwiseMax(body.min - organ.bounds().max);
  const double apart = gap.cwiseMax(0.0).norm();
  if (apart >= cutoff) return apart;

  const Vec3& a = pose.axis();
  const Vec3 any = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = a.cross(any).normalized(), v = a.cross(u);
  const ProbeDistance inside_body(pose);
  // The capsule's ends reach r beyond the segment; the other bodies' do not.
  const double reach = pose.shape() == ProbeShape::capsule ? r : 0.0;
  const double t0 = -reach, t1 = pose.length() + reach;
  const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) / (2 * r))));

  double best = INFINITY;  // the least distance at a point of the body
  std::priority_queue<Cell, std::vector<Cell>, std::greater<Cell>> open;
  const auto consider = [&](Cell cell) {
    const Vec3 p = pose.entry() + cell.centre.x() * a + cell.centre.y() * u + cell.centre.z() * v;
    const double h = cell.half.norm();
    const double to_body = inside_body(p);
    if (to_body > h) return;  // the cell misses the body
    // A cell wholly outside the organ's box is at least as far as the box.
    const double to_box = box_distance(organ.bounds(), p);
    if (to_box > h && to_box - h >= std::min(best, cutoff)) return;
    const double d = organ(p);
    // A body point lies within max(to_body, 0) of p: the least is at most this.
    best = std::min(best, d + std::max(to_body, 0.0));
    cell.lower = d - h;
    if (cell.lower < best - tolerance) open.push(cell);
  };
  for (int i = 0; i < n; ++i) {
    const double len = (t1 - t0) / n;
    consider({Vec3(t0 + (i + 0.5) * len, 0, 0), Vec3(len / 2, r, r)});
  }
  int cells = n;
  while (!open.empty() && cells < kMaxCells) {
    const Cell cell = open.top();
    if (cell.lower >= best - tolerance) break;  // every other cell is no lower
    if (cell.lower >= cutoff) return cell.lower;
    open.pop();
    int k = 0;
    cell.half.maxCoeff(&k);
    Cell half = cell;
    half.half[k] /= 2;
    for (double side : {-1.0, 1.0}) {
      Cell child = half;
      child.centre[k] += side * half.half[k];
      consider(child);
      ++cells;
    }
  }
  if (best == INFINITY) return cutoff;  // every cell was pruned as farther than the cutoff
  return best;
}

}  // namespace mirsplan
