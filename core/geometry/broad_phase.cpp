#include <algorithm>
#include <numeric>

#include <mirsplan/broad_phase.h>

namespace mirsplan {
namespace {

constexpr int kLeafSize = 4;

}  // namespace

BroadPhase::BroadPhase(const std::vector<Box>& boxes, const std::vector<PartRef>& refs) {
  if (boxes.empty()) return;
  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  nodes_.reserve(2 * boxes.size() / kLeafSize + 2);
  build(order, 0, static_cast<int>(order.size()), boxes);
  for (int i : order) refs_.push_back(refs[i]), boxes_.push_back(boxes[i]);
}

// Median split on the longest axis of the centres' extent; depth stays about
// log2(n / kLeafSize), far below the query stack's 64.
int BroadPhase::build(std::vector<int>& order, int begin, int end, const std::vector<Box>& boxes) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{Box::empty(), begin, end - begin, -1});
  Box bounds = Box::empty(), centres = Box::empty();
  for (int i = begin; i < end; ++i)
    bounds.extend(boxes[order[i]]), centres.extend(boxes[order[i]].center());
  nodes_[index].box = bounds;
  if (end - begin <= kLeafSize) return index;
  int axis = 0;
  const Vec3 extent = centres.extent();
  for (int k = 1; k < 3; ++k)
    if (extent[k] > extent[axis]) axis = k;
  const int middle = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                   [&](int a, int b) { return boxes[a].center()[axis] < boxes[b].center()[axis]; });
  const int left = build(order, begin, middle, boxes);
  const int right = build(order, middle, end, boxes);
  nodes_[index].first = left;
  nodes_[index].count = 0;
  nodes_[index].right = right;
  return index;
}

std::size_t BroadPhase::memory_bytes() const {
  return nodes_.capacity() * sizeof(Node) + refs_.capacity() * sizeof(PartRef) +
         boxes_.capacity() * sizeof(Box);
}

void BroadPhase::overlapping(const Box& query, std::vector<PartRef>* out) const {
  out->clear();
  visit_overlapping(query, [&](const PartRef& r) { out->push_back(r); });
  std::sort(out->begin(), out->end(), [](const PartRef& a, const PartRef& b) {
    return a.object != b.object ? a.object < b.object : a.part < b.part;
  });
}

}  // namespace mirsplan
