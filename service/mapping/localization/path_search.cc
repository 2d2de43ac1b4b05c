#include "service/mapping/localization/path_search.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "service/mapping/localization/step_evaluation.h"

namespace placegraph::mapping::localization {
namespace {

// Bounds are products in another order than the path weights': a hair of slack keeps them bounds.
constexpr double kBoundSlack = 1 + 1e-12;

struct Candidate {
  double bound = 0;  // of every path continuing through it
  uint32_t edge = 0;
};

bool HigherBound(const Candidate& a, const Candidate& b) { return a.bound > b.bound; }

// Branch and bound: the first segment's candidate edges are taken best bound first, and below
// each the paths grow depth-first, children best bound first. A path's bound is the product of
// its steps' StepWeightBound / 2 (factors <= 1 only shrink it); a path whose bound is below the
// k-th best W found so far is cut with everything below it. Only complete paths run the object
// correspondence (EvaluateStep), once per step of the current prefix.
class Search {
 public:
  Search(const LocalizationMap& map, const ObservedPath& path, size_t k, const PathLocalizerOptions& options,
         PathSearchStats& stats)
      : map_(map), path_(path), options_(options), best_(map, k), stats_(stats) {
    edges_.resize(path.segments.size());
    exact_.resize(path.segments.size());
    children_.resize(path.segments.size());
  }

  std::vector<RankedPath> Run() {
    std::vector<Candidate> seeds = FirstSegmentCandidates();
    std::sort(seeds.begin(), seeds.end(), HigherBound);
    for (const Candidate& seed : seeds) {
      if (seed.bound < best_.threshold()) break;  // the rest are lower still
      Grow(0, seed);
    }
    return best_.paths();
  }

 private:
  // Every directed edge whose length fits the first segment (found by length in its type bucket)
  // and, when more segments follow, that has a continuation fitting the next one.
  std::vector<Candidate> FirstSegmentCandidates() {
    std::vector<Candidate> seeds;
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
          if (path_.segments.size() > 1 && !HasContinuation(*it, 1)) continue;  // cheaper than its bound
          seeds.push_back({StepWeightBound(map_, first, *it, options_) / 2 * kBoundSlack, *it});
        }
      }
    }
    return seeds;
  }

  bool HasContinuation(uint32_t e, size_t depth) const {
    for (uint32_t next : map_.outgoing(map_.edges()[e].to)) {
      if (Fits(e, next, depth)) return true;
    }
    return false;
  }

  // Whether `next`, after `e`, fits segment `depth`'s length and the turn measured before it.
  bool Fits(uint32_t e, uint32_t next, size_t depth) const {
    return LengthFits(path_.segments[depth], map_.edges()[next].length_m, options_) &&
           TurnFits(map_, e, next, path_.segments[depth - 1].turn_at_end_rad, options_);
  }

  // `c` travelled as segment `depth`, after edges_[0 .. depth).
  void Grow(size_t depth, const Candidate& c) {
    edges_[depth] = c.edge;
    exact_known_ = std::min(exact_known_, depth);
    if (depth + 1 == path_.segments.size()) {
      Complete();
      return;
    }
    std::vector<Candidate>& children = children_[depth];  // reused: no allocation per node
    children.clear();
    for (uint32_t e : map_.outgoing(map_.edges()[c.edge].to)) {
      if (!Fits(c.edge, e, depth + 1)) continue;
      ++stats_.evaluated;
      const double bound = c.bound * (StepWeightBound(map_, path_.segments[depth + 1], e, options_) / 2);
      if (bound >= best_.threshold()) children.push_back({bound, e});
    }
    std::sort(children.begin(), children.end(), HigherBound);
    for (size_t i = 0; i < children.size() && children[i].bound >= best_.threshold(); ++i) {
      Grow(depth + 1, children[i]);
    }
  }

  // Scores edges_ exactly; the step weights of the prefix shared with the previous path are kept.
  void Complete() {
    ++stats_.completed;
    for (; exact_known_ < path_.segments.size(); ++exact_known_) {
      exact_[exact_known_] = EvaluateStep(map_, path_.segments[exact_known_], edges_[exact_known_], options_);
    }
    const double w = PathWeight(path_, exact_);
    if (w >= best_.threshold()) best_.Offer({edges_, w});
  }

  const LocalizationMap& map_;
  const ObservedPath& path_;
  const PathLocalizerOptions& options_;
  RankedPaths best_;
  PathSearchStats& stats_;
  std::vector<uint32_t> edges_;   // the path being grown
  std::vector<StepWeight> exact_;  // EvaluateStep of edges_[k], valid for k < exact_known_
  size_t exact_known_ = 0;
  std::vector<std::vector<Candidate>> children_;  // per depth
};

}  // namespace

std::vector<RankedPath> SearchBestPaths(const LocalizationMap& map, const ObservedPath& path, size_t k,
                                        const PathLocalizerOptions& options, PathSearchStats* stats) {
  PathSearchStats local;
  return Search(map, path, k, options, stats ? *stats : local).Run();
}

}  // namespace placegraph::mapping::localization
