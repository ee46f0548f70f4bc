// Broad phase over the scene's parts: a bounding-volume hierarchy of their
// axis-aligned boxes, built once with the scene, so that a query box (the
// probe's) visits only the subtrees it overlaps: a scene of thousands of parts
// costs little more than the few near the probe.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include <mirsplan/geometry.h>

namespace mirsplan {

struct PartRef {
  int object;
  int part;
};

class BroadPhase {
 public:
  BroadPhase() = default;
  BroadPhase(const std::vector<Box>& boxes, const std::vector<PartRef>& refs);

  // Calls visit(ref) for every part whose box overlaps `query` (touching
  // counts, as in Box::overlaps), in the order of the tree's leaves.
  template <class Visit>
  void visit_overlapping(const Box& query, Visit&& visit) const;
  // The same, but only parts whose boxes come within `radius` of the segment
  // a..b (`query` holds the segment grown by radius): a long probe's box
  // holds far more parts, when it lies across the abdomen, than come near
  // its axis. Conservative: the test is against each box grown by `radius`.
  template <class Visit>
  void visit_near_segment(const Box& query, const Vec3& a, const Vec3& b, double radius,
                          Visit&& visit) const;
  // Whether segment a..b meets `box` grown by `radius` on every side.
  static bool segment_meets(const Box& box, const Vec3& a, const Vec3& b, double radius);
  // The same as visit_overlapping, into `out` (cleared first), sorted by (object, part).
  void overlapping(const Box& query, std::vector<PartRef>* out) const;
  std::size_t size() const { return refs_.size(); }
  std::size_t memory_bytes() const;  // heap bytes of the hierarchy

 private:
  struct Node {
    Box box;
    int first;  // leaf: first index into refs_; inner: left child
    int count;  // leaf: number of refs; inner: 0
    int right;  // inner: right child
  };
  int build(std::vector<int>& order, int begin, int end, const std::vector<Box>& boxes);
  // Calls visit(ref) for every part whose box `accept` takes, descending only
  // into the subtrees whose boxes it takes (it must take a box's parent).
  template <class Accept, class Visit>
  void visit_accepted(Accept&& accept, Visit&& visit) const;
  static bool overlaps(const Box& a, const Box& b) {
    return a.min.x() <= b.max.x() && b.min.x() <= a.max.x() && a.min.y() <= b.max.y() &&
           b.min.y() <= a.max.y() && a.min.z() <= b.max.z() && b.min.z() <= a.max.z();
  }

  std::vector<Node> nodes_;
  std::vector<PartRef> refs_;  // leaf order
  std::vector<Box> boxes_;     // leaf order
};

inline bool BroadPhase::segment_meets(const Box& box, const Vec3& a, const Vec3& b, double radius) {
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double lo = box.min[k] - radius, hi = box.max[k] + radius, d = b[k] - a[k];
    if (d == 0.0) {
      if (a[k] < lo || a[k] > hi) return false;
      continue;
    }
    double enter = (lo - a[k]) / d, leave = (hi - a[k]) / d;
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter), t1 = std::min(t1, leave);
    if (t0 > t1) return false;
  }
  return true;
}

template <class Accept, class Visit>
void BroadPhase::visit_accepted(Accept&& accept, Visit&& visit) const {
  if (nodes_.empty()) return;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!accept(node.box)) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i)
        if (accept(boxes_[i])) visit(refs_[i]);
      continue;
    }
    stack[top++] = node.right;
    stack[top++] = node.first;
  }
}

template <class Visit>
void BroadPhase::visit_near_segment(const Box& query, const Vec3& a, const Vec3& b, double radius,
                                    Visit&& visit) const {
  visit_accepted(
      [&](const Box& box) { return overlaps(box, query) && segment_meets(box, a, b, radius); },
      visit);
}

template <class Visit>
void BroadPhase::visit_overlapping(const Box& query, Visit&& visit) const {
  visit_accepted([&](const Box& box) { return overlaps(box, query); }, visit);
}

}  // namespace mirsplan
