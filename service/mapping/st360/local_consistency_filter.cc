#include "service/mapping/st360/local_consistency_filter.h"

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "service/mapping/st360/covisibility.h"

namespace placegraph::mapping::st360 {

LocalConsistencyFilter::LocalConsistencyFilter(const LocalConsistencyOptions& options)
    : options_(options), grid_(options.cell_size_m, options.max_keyframes_per_cell) {}

std::optional<uint32_t> LocalConsistencyFilter::Add(uint32_t seq, const Eigen::Vector2d& position) {
  return grid_.Insert(seq, position);
}

std::vector<uint32_t> LocalConsistencyFilter::Surrounding(uint32_t seq, const KeyframeStore& store, double radius,
                                                          const std::function<bool(uint32_t)>& skip) const {
  const Eigen::Vector2d& p = store[seq].position;
  std::vector<std::pair<double, uint32_t>> around;
  grid_.ForEachNear(p, radius, [&](const KeyframeGrid::Entry& e) {
    if (e.seq != seq && !(skip && skip(e.seq))) around.emplace_back((e.position - p).squaredNorm(), e.seq);
  });
  std::sort(around.begin(), around.end());
  if (around.size() > static_cast<size_t>(options_.max_neighbours)) around.resize(options_.max_neighbours);
  std::vector<uint32_t> result;
  for (const auto& [d2, other] : around) result.push_back(other);
  return result;
}

std::optional<LocalConsistencyFilter::Vote> LocalConsistencyFilter::Poll(
    uint32_t seq, const KeyframeStore& store, const std::function<uint64_t(uint64_t)>& live,
    uint64_t current_place, const std::function<bool(uint32_t)>& skip, double same_spot_ratio) const {
  const KeyframeRecord& current = store[seq];
  std::map<uint64_t, int> votes;
  int vital = 0;
  for (uint32_t other : Surrounding(seq, store, options_.neighbour_radius_m, skip)) {
    const KeyframeRecord& r = store[other];
    if (!r.valid()) continue;
    if (CalibratedCovisibility(CovisibilityRatio(current.landmarks, r.landmarks), same_spot_ratio) < options_.t) continue;
    ++vital;
    ++votes[live(r.place)];
  }
  if (vital < options_.min_vital_frames) return std::nullopt;
  Vote vote;
  for (const auto& [place, n] : votes) {
    if (n > vote.votes) {
      vote.place = place;
      vote.votes = n;
    }
  }
  vote.vital_frames = vital;
  vote.current_votes = votes.count(current_place) ? votes[current_place] : 0;
  return vote;
}

std::optional<uint64_t> LocalConsistencyFilter::Correction(
    uint32_t seq, const KeyframeStore& store, const PlaceGraphBuilder& graph, const std::function<bool(uint32_t)>& skip,
    const std::function<bool(uint64_t, uint64_t)>& separated, double same_spot_ratio) const {
  const uint64_t current = graph.Live(store[seq].place);
  if (graph.keyframe_count(current) > static_cast<size_t>(options_.max_place_keyframes)) return std::nullopt;
  const auto live = [&graph](uint64_t place) { return graph.Live(place); };
  const std::optional<Vote> vote = Poll(seq, store, live, current, skip, same_spot_ratio);
  if (!vote || vote->place == 0 || vote->place == current || vote->votes <= vote->current_votes) return std::nullopt;
  if (separated(current, vote->place)) return std::nullopt;
  if (graph.keyframe_count(current) >= graph.keyframe_count(vote->place)) return std::nullopt;
  return vote->place;
}

}  // namespace placegraph::mapping::st360
