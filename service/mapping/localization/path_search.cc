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

// A path of the search tree: its last edge and its parent. `bound` is the product of its steps'
// StepWeightBound / 2, an upper bound of W for every path it continues into (factors <= 1).
struct TreeNode {
  uint32_t parent = kNoParent;
  uint32_t edge = 0;
  uint32_t depth = 0;  // segments covered
  double bound = 1;
};

struct Open {
  double bound = 0;
  uint32_t node = 0;
  bool operator<(const Open& o) const { return bound < o.bound; }
};

// Best-first: the open path of highest bound is taken next, from the heap of grown paths or from
// the first-segment edges sorted by bound (kept out of the heap: most are never taken). A complete
// path taken is scored exactly (the correspondence runs only there, its bound is all but exact:
// γ1 is small). The search ends when no open bound reaches the k-th best W.
class Search {
 public:
  Search(const LocalizationMap& map, const ObservedPath& path, size_t k, const PathLocalizerOptions& options,
         PathSearchStats& stats)
      : map_(map), path_(path), options_(options), best_(map, k), stats_(stats) {}

  std::vector<RankedPath> Run() {
    SeedFirstSegment();
    size_t next_seed = 0;
    while (true) {
      const bool from_heap = !open_.empty() && (next_seed == seeds_.size() || open_.top().bound >= seeds_[next_seed].bound);
      if (!from_heap && next_seed == seeds_.size()) break;
      const Open top = from_heap ? open_.top() : seeds_[next_seed];
      if (top.bound < best_.threshold()) break;  // nothing open can reach the k-th best
      if (from_heap) {
        open_.pop();
      } else {
        ++next_seed;
      }
      if (nodes_[top.node].depth == path_.segments.size()) {
        Complete(top.node);
      } else {
        Expand(top.node);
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
          const double bound = StepWeightBound(map_, first, *it, options_) / 2 * kBoundSlack;
          nodes_.push_back({kNoParent, *it, 1, bound});
          seeds_.push_back({bound, static_cast<uint32_t>(nodes_.size() - 1)});
        }
      }
    }
    std::sort(seeds_.begin(), seeds_.end(), [](const Open& x, const Open& y) { return y < x; });
  }

  void Expand(uint32_t n) {
    const TreeNode node = nodes_[n];  // a copy: nodes_ grows below
    const ObservedSegment& next = path_.segments[node.depth];
    const double turn = path_.segments[node.depth - 1].turn_at_end_rad;
    for (uint32_t e : map_.outgoing(map_.edges()[node.edge].to)) {
      if (!LengthFits(next, map_.edges()[e].length_m, options_)) continue;
      if (!TurnFits(map_, node.edge, e, turn, options_)) continue;
      ++stats_.evaluated;
      const double bound = node.bound * (StepWeightBound(map_, next, e, options_) / 2);
      if (bound < best_.threshold()) continue;
      nodes_.push_back({n, e, node.depth + 1, bound});
      open_.push({bound, static_cast<uint32_t>(nodes_.size() - 1)});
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
  std::vector<Open> seeds_;  // best first
  std::priority_queue<Open> open_;
};

}  // namespace

std::vector<RankedPath> SearchBestPaths(const LocalizationMap& map, const ObservedPath& path, size_t k,
                                        const PathLocalizerOptions& options, PathSearchStats* stats) {
  PathSearchStats local;
  return Search(map, path, k, options, stats ? *stats : local).Run();
}

}  // namespace placegraph::mapping::localization
