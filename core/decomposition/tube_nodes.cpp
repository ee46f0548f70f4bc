#include "decomposition/tube_nodes.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include <Eigen/Eigenvalues>

namespace mirsplan::decomposition {
namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();
// A node split across its longest axis must be this much longer that way
// (in variance) than across.
constexpr double kElongated = 2.5;
// A band's piece with fewer voxels joins the neighbour it is most linked to.
constexpr std::size_t kFewestVoxels = 8;
constexpr int kMeansRounds = 6;

// The value that occurs most often in `values` (the smallest of a tie).
int most_common(std::vector<int> values) {
  std::sort(values.begin(), values.end());
  int best = values[0], best_count = 0;
  for (std::size_t a = 0; a < values.size();) {
    std::size_t b = a;
    while (b < values.size() && values[b] == values[a]) ++b;
    if (static_cast<int>(b - a) > best_count)
      best = values[a], best_count = static_cast<int>(b - a);
    a = b;
  }
  return best;
}

}  // namespace

template <typename Accept>
std::vector<std::size_t> TubeNodes::component(std::size_t seed, Accept accept) {
  std::vector<std::size_t> out{seed};
  mark_[seed] = epoch_;
  for (std::size_t next = 0; next < out.size(); ++next) {
    solid_.for_each_link(out[next], [&](int, std::size_t u) {
      if (mark_[u] == epoch_ || !accept(u)) return;
      mark_[u] = epoch_;
      out.push_back(u);
    });
  }
  return out;
}

std::size_t TubeNodes::geodesic(const std::vector<std::size_t>& piece, std::size_t source) {
  for (std::size_t v : piece) distance_[v] = kFar;
  using Entry = std::pair<float, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance_[source] = 0;
  queue.push({0.0f, source});
  std::size_t farthest = source;
  while (!queue.empty()) {
    // Not a structured binding: a lambda below captures them (C++17).
    const float d = queue.top().first;
    const std::size_t v = queue.top().second;
    queue.pop();
    if (d > distance_[v]) continue;
    if (d > distance_[farthest] || (d == distance_[farthest] && v < farthest)) farthest = v;
    solid_.for_each_link(v, [&](int s, std::size_t u) {
      const float du = d + static_cast<float>(VoxelSolid::kSteps[s].length * solid_.h());
      if (du < distance_[u]) distance_[u] = du, queue.push({du, u});
    });
  }
  return farthest;
}

void TubeNodes::finish(TubeNode& node) const {
  node.centroid.setZero();
  node.d_lo = INFINITY, node.d_hi = -INFINITY;
  for (std::size_t v : node.voxels) {
    node.centroid += solid_.centre(v);
    node.d_lo = std::min(node.d_lo, static_cast<double>(distance_[v]));
    node.d_hi = std::max(node.d_hi, static_cast<double>(distance_[v]));
  }
  node.centroid /= static_cast<double>(node.voxels.size());
}

TubeNodes::TubeNodes(const VoxelSolid& solid, double segment)
    : solid_(solid),
      label_(solid.size(), -1),
      distance_(solid.size(), kFar),
      mark_(solid.size(), 0) {
  ++epoch_;
  std::vector<std::vector<std::size_t>> pieces;
  for (std::size_t v = 0; v < solid.size(); ++v)
    if (solid.inside(v) && mark_[v] != epoch_)
      pieces.push_back(component(v, [](std::size_t) { return true; }));
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const std::vector<std::size_t>& piece = pieces[p];
    const std::size_t end = geodesic(piece, geodesic(piece, piece.front()));
    ends_.push_back(end);
    geodesic(piece, end);

    double longest = 0;
    for (std::size_t v : piece) longest = std::max(longest, static_cast<double>(distance_[v]));
    const long bands = std::max(1L, std::lround(longest / segment));
    const double width = longest > 0 ? longest / static_cast<double>(bands) : 1.0;
    auto band = [&](std::size_t v) {
      return std::min(bands - 1, static_cast<long>(distance_[v] / width));
    };
    ++epoch_;
    for (std::size_t v : piece) {
      if (mark_[v] == epoch_) continue;
      const long b = band(v);
      TubeNode node;
      node.voxels = component(v, [&](std::size_t u) { return band(u) == b; });
      node.piece = static_cast<int>(p);
      for (std::size_t u : node.voxels) label_[u] = static_cast<int>(nodes_.size());
      finish(node);
      nodes_.push_back(std::move(node));
    }
  }
  merge_small_nodes();
}

void TubeNodes::merge_small_nodes() {
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    if (nodes_[k].voxels.size() >= kFewestVoxels) continue;
    const int into = most_linked(static_cast<int>(k));
    if (into >= 0) {
      merge(static_cast<int>(k), into);
    } else {  // a speck of its own: too small to be a part
      for (std::size_t v : nodes_[k].voxels) label_[v] = -1;
      nodes_[k].voxels.clear();
    }
  }
  // Renumber the nodes that are left.
  std::vector<int> renumber(nodes_.size(), -1);
  std::vector<TubeNode> kept;
  for (std::size_t k = 0; k < nodes_.size(); ++k)
    if (!nodes_[k].voxels.empty())
      renumber[k] = static_cast<int>(kept.size()), kept.push_back(std::move(nodes_[k]));
  for (int& l : label_)
    if (l >= 0) l = renumber[l];
  nodes_ = std::move(kept);
}

std::vector<int> TubeNodes::links_out(int k) const {
  std::vector<int> out;
  for (std::size_t v : nodes_[k].voxels)
    solid_.for_each_link(v, [&](int, std::size_t u) {
      if (label_[u] != k && label_[u] >= 0) out.push_back(label_[u]);
    });
  return out;
}

std::vector<int> TubeNodes::neighbours(int k) const {
  std::vector<int> out = links_out(k);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> TubeNodes::split(int k, SplitBy how) {
  const TubeNode& node = nodes_[k];
  std::function<bool(std::size_t)> side;
  const double h = solid_.h();
  if (how == SplitBy::distance) {
    if (node.d_hi - node.d_lo < 2 * h) return {k};
    const double middle = 0.5 * (node.d_lo + node.d_hi);
    side = [this, middle](std::size_t v) { return distance_[v] >= middle; };
  } else {
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (std::size_t v : node.voxels) {
      const Vec3 d = solid_.centre(v) - node.centroid;
      scatter += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter / node.voxels.size());
    // Only a node much longer one way than any other (a band that bends
    // round the tube's start) or one where three or more lengths meet (a
    // blob where loops merge): on a short length of tube this would cut it
    // lengthwise.
    if (eigen.eigenvalues()[2] < kElongated * eigen.eigenvalues()[1] && neighbours(k).size() < 3)
      return {k};
    if (std::sqrt(eigen.eigenvalues()[2]) < h) return {k};
    // Two means (Lloyd's), started a standard deviation either side along
    // the longest axis.
    const Vec3 axis = std::sqrt(eigen.eigenvalues()[2]) * eigen.eigenvectors().col(2);
    Vec3 a = node.centroid - axis, b = node.centroid + axis;
    for (int round = 0; round < kMeansRounds; ++round) {
      Vec3 sum_a = Vec3::Zero(), sum_b = Vec3::Zero();
      double n_a = 0, n_b = 0;
      for (std::size_t v : node.voxels) {
        const Vec3 p = solid_.centre(v);
        if ((p - b).squaredNorm() < (p - a).squaredNorm())
          sum_b += p, ++n_b;
        else
          sum_a += p, ++n_a;
      }
      if (n_a == 0 || n_b == 0) return {k};
      a = sum_a / n_a, b = sum_b / n_b;
    }
    side = [this, a, b](std::size_t v) {
      const Vec3 p = solid_.centre(v);
      return (p - b).squaredNorm() < (p - a).squaredNorm();
    };
  }
  ++epoch_;
  std::vector<std::vector<std::size_t>> halves;
  for (std::size_t v : node.voxels) {
    if (mark_[v] == epoch_) continue;
    const bool s = side(v);
    halves.push_back(component(v, [&](std::size_t u) { return label_[u] == k && side(u) == s; }));
  }
  join_fragments(halves);
  if (halves.size() < 2) {
    for (const auto& half : halves)
      for (std::size_t u : half) label_[u] = k;
    return {k};
  }
  const int piece = node.piece;
  std::vector<int> made{k};
  for (std::size_t u : halves[0]) label_[u] = k;
  nodes_[k].voxels = std::move(halves[0]);
  finish(nodes_[k]);
  for (std::size_t m = 1; m < halves.size(); ++m) {
    TubeNode extra;
    extra.voxels = std::move(halves[m]);
    extra.piece = piece;
    const int id = static_cast<int>(nodes_.size());
    for (std::size_t u : extra.voxels) label_[u] = id;
    finish(extra);
    nodes_.push_back(std::move(extra));
    made.push_back(id);
  }
  return made;
}

void TubeNodes::join_fragments(std::vector<std::vector<std::size_t>>& halves) {
  // Tag each half's voxels (-2 - index) to see which half a link reaches.
  for (std::size_t m = 0; m < halves.size(); ++m)
    for (std::size_t u : halves[m]) label_[u] = -2 - static_cast<int>(m);
  for (std::size_t m = 0; m < halves.size(); ++m) {
    if (halves[m].empty() || halves[m].size() >= kFewestVoxels) continue;
    std::vector<int> linked;
    for (std::size_t v : halves[m])
      solid_.for_each_link(v, [&](int, std::size_t u) {
        const int other = -2 - label_[u];
        if (label_[u] <= -2 && other != static_cast<int>(m) && !halves[other].empty())
          linked.push_back(other);
      });
    if (linked.empty()) continue;
    const int into = most_common(linked);
    for (std::size_t u : halves[m]) label_[u] = -2 - into;
    halves[into].insert(halves[into].end(), halves[m].begin(), halves[m].end());
    halves[m].clear();
  }
  halves.erase(std::remove_if(halves.begin(), halves.end(),
                              [](const std::vector<std::size_t>& x) { return x.empty(); }),
               halves.end());
}

void TubeNodes::merge(int k, int into) {
  for (std::size_t v : nodes_[k].voxels) label_[v] = into;
  TubeNode& target = nodes_[into];
  target.voxels.insert(target.voxels.end(), nodes_[k].voxels.begin(), nodes_[k].voxels.end());
  finish(target);
  nodes_[k].voxels.clear();
}

int TubeNodes::most_linked(int k) const {
  const std::vector<int> linked = links_out(k);
  return linked.empty() ? -1 : most_common(linked);
}

void TubeNodes::undo_split(const TubeNode& before, const std::vector<int>& made) {
  const int k = made.front();
  for (std::size_t m = made.size(); m-- > 1;) {
    for (std::size_t u : nodes_[made[m]].voxels) label_[u] = k;
    nodes_.pop_back();  // the split appended them last
  }
  nodes_[k] = before;
}

std::vector<int> TubeNodes::chain_order() const {
  std::vector<int> order;
  std::vector<bool> seen(nodes_.size(), false);
  auto walk = [&](int start) {
    std::vector<int> stack{start};
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      if (seen[k]) continue;
      seen[k] = true;
      order.push_back(k);
      std::vector<int> next = neighbours(k);
      // Farthest from the end last on the stack, so it is walked first: on a
      // ring the walk goes on round rather than back across the start.
      std::sort(next.begin(), next.end(),
                [&](int a, int b) { return nodes_[a].d_lo < nodes_[b].d_lo; });
      for (int j : next)
        if (!seen[j]) stack.push_back(j);
    }
  };
  for (std::size_t end : ends_)
    if (label_[end] >= 0) walk(label_[end]);
  for (std::size_t k = 0; k < nodes_.size(); ++k)
    if (!seen[k] && !nodes_[k].voxels.empty()) walk(static_cast<int>(k));
  return order;
}

double TubeNodes::centreline_length() const {
  // A minimum spanning tree of the nodes' links (Prim's, O(n²) with n a few
  // thousand at most): a node's neighbours across a tube are linked to each
  // other too, and counting such triangles would lengthen the line. A link
  // that closes a longer cycle (a ring) is counted again afterwards.
  const std::size_t n = nodes_.size();
  std::vector<double> reach(n, INFINITY);
  std::vector<int> parent(n, -1);
  std::vector<bool> done(n, false);
  std::vector<std::vector<int>> next(n), tree(n);
  std::size_t live = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (!nodes_[k].voxels.empty()) next[k] = neighbours(static_cast<int>(k)), ++live;
  auto gap = [&](std::size_t a, std::size_t b) {
    return (nodes_[a].centroid - nodes_[b].centroid).norm();
  };
  double length = 0;
  for (std::size_t added = 0; added < live; ++added) {
    std::size_t best = n;
    for (std::size_t k = 0; k < n; ++k)
      if (!done[k] && !nodes_[k].voxels.empty() && (best == n || reach[k] < reach[best])) best = k;
    done[best] = true;
    if (parent[best] >= 0) {
      length += reach[best];
      tree[best].push_back(parent[best]);
      tree[parent[best]].push_back(static_cast<int>(best));
    }
    for (int j : next[best])
      if (!done[j] && gap(best, j) < reach[j])
        reach[j] = gap(best, j), parent[j] = static_cast<int>(best);
    // An end of the line: half its length beyond its centroid.
    if (next[best].size() <= 1)
      length += (next[best].empty() ? 1.0 : 0.5) * (nodes_[best].d_hi - nodes_[best].d_lo);
  }
  // Within three links of each other on the tree: a triangle, not a ring.
  auto near_on_tree = [&](int a, int b) {
    std::vector<int> frontier{a}, seen{a};
    for (int depth = 0; depth < 3; ++depth) {
      std::vector<int> further;
      for (int x : frontier)
        for (int y : tree[x]) {
          if (y == b) return true;
          if (std::find(seen.begin(), seen.end(), y) == seen.end())
            seen.push_back(y), further.push_back(y);
        }
      frontier = std::move(further);
    }
    return false;
  };
  for (std::size_t a = 0; a < n; ++a)
    for (int b : next[a])
      if (b > static_cast<int>(a) && parent[a] != b && parent[b] != static_cast<int>(a) &&
          !near_on_tree(static_cast<int>(a), b))
        length += gap(a, static_cast<std::size_t>(b));
  return length;
}

}  // namespace mirsplan::decomposition
