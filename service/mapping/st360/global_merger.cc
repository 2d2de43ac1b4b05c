#include "service/mapping/st360/global_merger.h"

#include <algorithm>
#include <limits>
#include <map>
#include <tuple>
#include <vector>

#include "service/mapping/st360/change_probability.h"

namespace placegraph::mapping::st360 {
namespace {

// Keyframes of a place examined for resemblance: all of a small place, an even sample of a big one.
constexpr size_t kMaxKeyframesExamined = 32;

}  // namespace

std::map<uint64_t, GlobalMerger::Neighbour> GlobalMerger::Surrounding(uint64_t place, const PlaceGraphBuilder& graph,
                                                                      const PlaceExtentIndex& index,
                                                                      const KeyframeStore& store) const {
  const core::Place& p = graph.place(place);
  std::map<uint64_t, Neighbour> result;
  for (uint64_t n : graph.Neighbours(place)) result[n].distance_m = (graph.place(n).centroid - p.centroid).norm();
  const std::vector<uint32_t>& seqs = graph.seqs(place);
  const size_t step = std::max<size_t>(1, seqs.size() / kMaxKeyframesExamined);
  for (size_t i = 0; i < seqs.size(); i += step) {
    const KeyframeRecord& k = store[seqs[i]];
    for (const auto& c : index.Near(k.position, neighbour_radius_m_, nullptr)) {
      const uint64_t live = graph.Live(c.place);
      if (live == place) continue;
      auto [it, inserted] = result.try_emplace(live, Neighbour{c.distance_m, std::nullopt});
      Neighbour& n = it->second;
      n.distance_m = std::min(n.distance_m, c.distance_m);
      for (uint32_t ref : c.references) {
        if (k.landmarks_released) break;  // its place and distance count, its view is gone
        const double pc = ChangeProbability(change_, k.view(), store[ref].view(), calibration_.same_spot_ratio()).p_change;
        if (!n.p_change || pc < *n.p_change) n.p_change = pc;
      }
    }
  }
  return result;
}

bool GlobalMerger::Resembles(const Neighbour& n) const {
  return !options_.require_same_scene || (n.p_change && *n.p_change <= change_.change_threshold);
}

std::optional<GlobalMerger::Merge> GlobalMerger::Examine(uint64_t place, const PlaceGraphBuilder& graph,
                                                         const PlaceExtentIndex& index, const KeyframeStore& store,
                                                         const PlaceAffinity& affinity,
                                                         const std::function<bool(uint64_t)>& occupied,
                                                         const std::function<bool(uint64_t, uint64_t)>& separated) const {
  if (!graph.IsLive(place) || occupied(place)) return std::nullopt;
  const auto apart = [&](uint64_t other) { return separated && separated(place, other); };
  const core::Place& p = graph.place(place);
  const std::map<uint64_t, Neighbour> around = Surrounding(place, graph, index, store);
  if (options_.sliver_extent_m > 0.0 && !around.empty() && !p.extent.isEmpty() &&
      p.extent.diagonal().norm() < options_.sliver_extent_m && graph.Neighbours(place).size() >= 2) {
    // Robots turn and wait in doorways: a place that small between two others is no room.
    return Nearest(place, around, Rule::kSliver, [](uint64_t, const Neighbour& n) -> std::optional<double> {
      return n.p_change ? *n.p_change : 1.0 + n.distance_m;  // compared ones first
    });
  }
  if (p.keyframes.size() < static_cast<size_t>(options_.min_keyframes)) {
    return Nearest(place, around, Rule::kTooFewKeyframes, [&](uint64_t other, const Neighbour& n) -> std::optional<double> {
      if (!Resembles(n) || apart(other)) return std::nullopt;
      return options_.require_same_scene ? *n.p_change : n.distance_m;
    });
  }
  for (const auto& [other, n] : around) {
    if (occupied(other) || !Resembles(n) || apart(other)) continue;
    const core::Place& q = graph.place(other);
    if ((q.centroid - p.centroid).norm() >= options_.min_centroid_distance_m) continue;
    return SmallerIntoLarger(place, other, graph, Rule::kTooClose);
  }
  if (options_.affinity_threshold > 0.0) {
    const size_t degree = graph.Neighbours(place).size();
    for (uint64_t other : affinity.Partners(place)) {
      if (!graph.IsLive(other) || occupied(other) || apart(other)) continue;
      // A dead end ("a place with only one entrance and exit", a node by the paper's own criteria,
      // §IV-B 2) does not dissolve into a hub; a piece of it (on the way in) may join it.
      const size_t other_degree = graph.Neighbours(other).size();
      if (options_.protect_dead_ends && ((degree <= 1 && other_degree > 2) || (other_degree <= 1 && degree > 2))) {
        continue;
      }
      if (AffinityMerges(affinity, graph, place, other, degree, other_degree)) {
        return SmallerIntoLarger(place, other, graph, Rule::kAlike);
      }
    }
  }
  return std::nullopt;
}

bool GlobalMerger::AffinityMerges(const PlaceAffinity& affinity, const PlaceGraphBuilder& graph, uint64_t a,
                                  uint64_t b, size_t degree_a, size_t degree_b) const {
  const PlaceAffinity::Stat between = affinity.Between(a, b);
  if (between.pairs < static_cast<uint32_t>(options_.affinity_min_pairs)) return false;
  const size_t hub = static_cast<size_t>(options_.hub_min_neighbours);
  const bool hubs = options_.hub_affinity_threshold > 0.0 && degree_a >= hub && degree_b >= hub;
  if (between.mean() < (hubs ? options_.hub_affinity_threshold : options_.affinity_threshold)) return false;
  const auto network_piece = [&](uint64_t p, size_t degree) {
    return options_.network_min_keyframes > 0 &&
           graph.keyframe_count(p) >= static_cast<size_t>(options_.network_min_keyframes) &&
           degree >= static_cast<size_t>(options_.network_min_neighbours);
  };
  if (hubs) {
    // The larger a network piece, the smaller one too or a hub large enough to join it.
    const bool a_larger = graph.keyframe_count(a) >= graph.keyframe_count(b);
    const auto [larger, larger_degree, smaller, smaller_degree] =
        a_larger ? std::tuple{a, degree_a, b, degree_b} : std::tuple{b, degree_b, a, degree_a};
    const int joiner = options_.network_joiner_min_keyframes;
    const bool joins = joiner > 0 && graph.keyframe_count(smaller) >= static_cast<size_t>(joiner);
    if (network_piece(larger, larger_degree) && (joins || network_piece(smaller, smaller_degree))) return true;
  }
  // A place with no pairs inside counts as fully coherent: only the other one's coherence binds.
  const auto coherence = [&](uint64_t p) {
    const PlaceAffinity::Stat within = affinity.Within(p);
    return within.pairs == 0 ? 1.0 : within.mean();
  };
  return between.mean() >= options_.min_affinity_to_within * std::min(coherence(a), coherence(b));
}

std::optional<GlobalMerger::Merge> GlobalMerger::Nearest(
    uint64_t place, const std::map<uint64_t, Neighbour>& around, Rule rule,
    const std::function<std::optional<double>(uint64_t, const Neighbour&)>& key) {
  std::optional<Merge> best;
  double best_key = std::numeric_limits<double>::infinity();
  for (const auto& [other, n] : around) {
    const std::optional<double> k = key(other, n);
    if (k && *k < best_key) {
      best_key = *k;
      best = Merge{place, other, rule};
    }
  }
  return best;
}

GlobalMerger::Merge GlobalMerger::SmallerIntoLarger(uint64_t a, uint64_t b, const PlaceGraphBuilder& graph,
                                                   Rule rule) {
  const size_t na = graph.keyframe_count(a);
  const size_t nb = graph.keyframe_count(b);
  const bool a_survives = na > nb || (na == nb && a < b);
  return a_survives ? Merge{b, a, rule} : Merge{a, b, rule};
}

void GlobalMerger::Run(const PlaceGraphBuilder& graph, const PlaceExtentIndex& index, const KeyframeStore& store,
                       const PlaceAffinity& affinity, const std::function<bool(uint64_t)>& occupied,
                       const std::function<void(const Merge&)>& merge,
                       const std::function<bool(uint64_t, uint64_t)>& separated) {
  since_run_ = 0;
  std::set<uint64_t> kept;
  while (!changed_.empty()) {
    const uint64_t place = *changed_.begin();
    changed_.erase(changed_.begin());
    if (!graph.IsLive(place)) continue;
    if (occupied(place)) {
      kept.insert(place);
      continue;
    }
    if (std::optional<Merge> m = Examine(place, graph, index, store, affinity, occupied, separated)) {
      merge(*m);
      changed_.insert(m->target);
    }
  }
  changed_ = std::move(kept);
}

}  // namespace placegraph::mapping::st360
