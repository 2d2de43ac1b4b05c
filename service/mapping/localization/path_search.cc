#include "service/mapping/localization/path_search.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <queue>

#include "service/mapping/localization/step_evaluation.h"

namespace placegraph::mapping::localization {
namespace {

constexpr uint32_t kNoParent = std::numeric_limits<uint32_t>::max();
// Bounds are products in another order than ScorePath's: a hair of slack keeps them upper bounds.
constexpr double kBoundSlack = 1 + 1e-12;

// A path of the search tree: its last edge and its parent. `prefix` is the product of the exact
// step factors (weight / 2) of its steps, the last one included once `evaluated`.
struct TreeNode {
  uint32_t parent = kNoParent;
  uint32_t edge = 0;
  uint32_t depth = 0;  // segments covered, the last one included
  double prefix = 1;
  bool evaluated = false;
};

struct Open {
  double bound = 0;
  uint32_t node = 0;
  bool operator<(const Open& o) const { return bound < o.bound; }
};

class Search {
 public:
  Search(const LocalizationMap& map, const ObservedPath& path, size_t k, const PathLocalizerOptions& options,
         PathSearchStats& stats)
      : map_(map), path_(path), options_(options), best_(map, k), stats_(stats) {}

  std::vector<RankedPath> Run() {
    SeedFirstSegment();
    while (!open_.empty()) {
      const Open top = open_.top();
      if (top.bound < best_.threshold()) break;  // nothing open can reach the k-th best
      open_.pop();
      if (nodes_[top.node].evaluated) {
        Expand(top.node);
      } else {
        Evaluate(top.node);
      }
    }
    return best_.paths();
  }

 private:
  // Every directed edge whose length fits the first segment, found by length in its type bucket.
  void SeedFirstSegment() {
    const ObservedSegment& first = path_.segments.front();
    const double s = first.travelled_m, g = options_.length_gate_m, f = options_.length_gate_fraction;
    // The lengths LengthFits can accept, a little widened (it decides each edge exactly).
    const double lo = (s - g) / (1 + f) - 1e-9;
    const double hi = first.kind == SegmentKind::kFull && f < 1 ? (s + g) / (1 - f) + 1e-9
                                                                 : std::numeric_limits<double>::infinity();
    for (int a = 0; a < kJunctionTypeCount; ++a) {
      for (int b = 0; b < kJunctionTypeCount; ++b) {
        const auto bucket = map_.by_types(static_cast<core::JunctionType>(a), static_cast<core::JunctionType>(b));
        auto it = std::lower_bound(bucket.begin(), bucket.end(), lo,
                                   [this](uint32_t e, double v) { return map_.edges()[e].length_m < v; });
        for (; it != bucket.end() && map_.edges()[*it].length_m <= hi; ++it) {
          if (!LengthFits(first, map_.edges()[*it].length_m, options_)) continue;
          ++stats_.candidates;
          PushChild(kNoParent, *it, 1.0, 0);
        }
      }
    }
  }

  void PushChild(uint32_t parent, uint32_t e, double parent_prefix, uint32_t depth) {
    const double bound = parent_prefix * StepWeightBound(map_, path_.segments[depth], e, options_) / 2 * kBoundSlack;
    if (bound < best_.threshold()) return;
    nodes_.push_back({parent, e, depth + 1, parent_prefix, false});
    open_.push({bound, static_cast<uint32_t>(nodes_.size() - 1)});
  }

  void Evaluate(uint32_t n) {
    ++stats_.evaluated;
    TreeNode& node = nodes_[n];
    node.prefix *= EvaluateStep(map_, path_.segments[node.depth - 1], node.edge, options_).weight / 2;
    node.evaluated = true;
    if (node.depth == path_.segments.size()) {
      Complete(n);
    } else if (node.prefix * kBoundSlack >= best_.threshold()) {
      open_.push({node.prefix * kBoundSlack, n});
    }
  }

  void Expand(uint32_t n) {
    const TreeNode node = nodes_[n];  // a copy: PushChild grows nodes_
    const ObservedSegment& next = path_.segments[node.depth];
    const double turn = path_.segments[node.depth - 1].turn_at_end_rad;
    for (uint32_t e : map_.outgoing(map_.edges()[node.edge].to)) {
      if (!LengthFits(next, map_.edges()[e].length_m, options_)) continue;
      if (!TurnFits(map_, node.edge, e, turn, options_)) continue;
      PushChild(n, e, node.prefix, node.depth);
    }
  }

  void Complete(uint32_t n) {
    ++stats_.completed;
    std::vector<uint32_t> edges(nodes_[n].depth);
    for (uint32_t at = n; at != kNoParent; at = nodes_[at].parent) edges[nodes_[at].depth - 1] = nodes_[at].edge;
    const double w = ScorePath(map_, path_, edges, options_);
    if (w >= best_.threshold()) best_.Offer({std::move(edges), w});
  }

  const LocalizationMap& map_;
  const ObservedPath& path_;
  const PathLocalizerOptions& options_;
  RankedPaths best_;
  PathSearchStats& stats_;
  std::vector<TreeNode> nodes_;
  std::priority_queue<Open> open_;
};

}  // namespace

std::vector<RankedPath> SearchBestPaths(const LocalizationMap& map, const ObservedPath& path, size_t k,
                                        const PathLocalizerOptions& options, PathSearchStats* stats) {
  PathSearchStats local;
  return Search(map, path, k, options, stats ? *stats : local).Run();
}

}  // namespace placegraph::mapping::localization
