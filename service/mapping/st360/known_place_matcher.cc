#include "service/mapping/st360/known_place_matcher.h"

#include <algorithm>
#include <limits>

namespace placegraph::mapping::st360 {

KnownPlaceMatcher::KnownPlaceMatcher(const PlaceMatchOptions& options, const KeyframeStore& store,
                                     const PlaceExtentIndex& index, const PlaceGraphBuilder& graph, PChange p_change)
    : options_(options), store_(store), index_(index), graph_(graph), p_change_(std::move(p_change)) {}

std::vector<std::pair<uint64_t, double>> KnownPlaceMatcher::Resemblances(uint32_t seq,
                                                                         std::optional<uint32_t> own_newer_than) const {
  const KeyframeRecord& record = store_[seq];
  auto skip = [&](uint32_t other) {
    return other == seq || (own_newer_than && store_[other].robot == record.robot && other > *own_newer_than);
  };
  std::vector<std::pair<uint64_t, double>> result;
  for (const auto& candidate : index_.Near(record.position, options_.search_radius_m, skip)) {
    double best = std::numeric_limits<double>::infinity();
    for (uint32_t reference : candidate.references) best = std::min(best, p_change_(seq, reference));
    result.emplace_back(graph_.Live(candidate.place), best);
  }
  std::stable_sort(result.begin(), result.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  return result;
}

std::optional<uint64_t> KnownPlaceMatcher::Match(uint32_t seq, std::optional<uint32_t> own_newer_than,
                                                 uint64_t excluded) const {
  for (const auto& [place, p_change] : Resemblances(seq, own_newer_than)) {
    if (p_change > options_.join_threshold) break;
    if (place != excluded) return place;
  }
  return std::nullopt;
}

std::optional<uint64_t> KnownPlaceMatcher::Better(uint32_t seq, uint32_t reference, uint64_t current,
                                                  double p_reference) const {
  if (options_.switch_margin <= 0.0) return std::nullopt;
  const auto resemblances = Resemblances(seq, reference);
  if (resemblances.empty()) return std::nullopt;
  double p_current = p_reference;
  for (const auto& [place, p] : resemblances) {
    if (place == current) p_current = std::min(p_current, p);
  }
  const auto& [best, p_best] = resemblances.front();
  if (best == current || p_best > options_.join_threshold || p_best + options_.switch_margin > p_current) {
    return std::nullopt;
  }
  return best;
}

}  // namespace placegraph::mapping::st360
