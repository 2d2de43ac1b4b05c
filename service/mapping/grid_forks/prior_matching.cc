#include "service/mapping/grid_forks/prior_matching.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <tuple>

#include "service/core/junction_graph.h"

namespace placegraph::mapping::grid_forks {
namespace {

constexpr size_t kUnmatched = static_cast<size_t>(-1);

// Greedy one-to-one over pairs within `radius` that `accept`, nearest first.
template <typename Accept>
void MatchPairs(const std::vector<core::JunctionInfo>& observed, const std::vector<core::PriorJunction>& prior,
                double radius, Accept accept, std::vector<size_t>& observed_of_prior,
                std::vector<size_t>& prior_of_observed) {
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t p = 0; p < prior.size(); ++p) {
    if (observed_of_prior[p] != kUnmatched) continue;
    for (size_t o = 0; o < observed.size(); ++o) {
      if (prior_of_observed[o] != kUnmatched || !accept(prior[p], observed[o])) continue;
      const double d = std::hypot(prior[p].x - observed[o].x, prior[p].y - observed[o].y);
      if (d <= radius) pairs.emplace_back(d, p, o);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [d, p, o] : pairs) {
    if (observed_of_prior[p] != kUnmatched || prior_of_observed[o] != kUnmatched) continue;
    observed_of_prior[p] = o;
    prior_of_observed[o] = p;
  }
}

}  // namespace

Status PriorMatchOptions::Validate() const {
  if (!(match_radius_m > 0.0)) return InvalidArgument("match_radius_m must be > 0");
  return Status::Ok();
}

MergedJunctionLayer MergePriorLayer(const std::vector<core::JunctionInfo>& observed,
                                    const std::vector<core::CorridorEdgeInfo>& observed_edges,
                                    const std::vector<core::PriorJunction>& prior,
                                    const std::vector<core::PriorCorridor>& corridors,
                                    const PriorMatchOptions& options) {
  assert(options.Validate().ok());
  std::vector<size_t> observed_of_prior(prior.size(), kUnmatched);
  std::vector<size_t> prior_of_observed(observed.size(), kUnmatched);
  MatchPairs(observed, prior, options.match_radius_m,
             [](const core::PriorJunction& p, const core::JunctionInfo& o) { return p.type == o.type; },
             observed_of_prior, prior_of_observed);
  std::vector<bool> confirmed(prior.size(), false);
  for (size_t p = 0; p < prior.size(); ++p) confirmed[p] = observed_of_prior[p] != kUnmatched;
  MatchPairs(observed, prior, options.match_radius_m,
             [](const core::PriorJunction&, const core::JunctionInfo&) { return true; }, observed_of_prior,
             prior_of_observed);

  const auto prior_id = [](size_t i) { return core::kPriorIdBase + 1 + i; };
  MergedJunctionLayer merged;
  merged.junctions = observed;
  for (size_t o = 0; o < observed.size(); ++o) {
    const size_t p = prior_of_observed[o];
    if (p != kUnmatched && confirmed[p]) {
      merged.junctions[o].origin = core::JunctionOrigin::kConfirmed;
      merged.junctions[o].matched_id = prior_id(p);
    }
  }
  // Where each prior junction is listed: its own id, or the observed junction that confirmed it.
  std::vector<uint64_t> listed_as(prior.size());
  for (size_t p = 0; p < prior.size(); ++p) {
    if (confirmed[p]) {
      listed_as[p] = observed[observed_of_prior[p]].junction_id;
      continue;
    }
    listed_as[p] = prior_id(p);
    core::JunctionInfo j;
    j.junction_id = prior_id(p);
    j.type = prior[p].type;
    j.x = prior[p].x;
    j.y = prior[p].y;
    const bool contradicted = observed_of_prior[p] != kUnmatched;
    j.origin = contradicted ? core::JunctionOrigin::kContradicted : core::JunctionOrigin::kPrior;
    j.matched_id = contradicted ? observed[observed_of_prior[p]].junction_id : 0;
    merged.junctions.push_back(j);
  }
  merged.edges = observed_edges;
  for (size_t c = 0; c < corridors.size(); ++c) {
    const core::PriorCorridor& corridor = corridors[c];
    if (corridor.from_index >= prior.size() || corridor.to_index >= prior.size()) continue;
    const auto [from, to] = std::minmax(listed_as[corridor.from_index], listed_as[corridor.to_index]);
    if (from == to) continue;
    core::CorridorEdgeInfo e;
    e.edge_id = prior_id(c);
    e.from_id = from;
    e.to_id = to;
    e.length_m = corridor.length_m;
    e.width_m = corridor.width_m;
    merged.edges.push_back(e);
  }
  return merged;
}

}  // namespace placegraph::mapping::grid_forks
