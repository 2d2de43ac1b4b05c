#include "service/ingest/place_id_translation.h"

#include <algorithm>
#include <tuple>

namespace placegraph::ingest {
namespace {

std::pair<uint64_t, uint64_t> Unordered(uint64_t a, uint64_t b) { return {std::min(a, b), std::max(a, b)}; }

}  // namespace

void PlaceIdTranslation::CountShared(uint64_t stored_place, uint64_t segmenter_place) {
  if (stored_place != 0 && segmenter_place != 0) ++shared_[{stored_place, segmenter_place}];
}

void PlaceIdTranslation::Match(const std::set<uint64_t>& segmenter_live, const std::set<uint64_t>& stored_ids,
                               const std::vector<core::PlaceEdge>& stored_edges) {
  std::vector<std::tuple<uint64_t, uint64_t, uint64_t>> pairs;  // (keyframes, stored, segmenter)
  for (const auto& [key, count] : shared_) {
    if (segmenter_live.count(key.second)) pairs.emplace_back(count, key.first, key.second);
  }
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
    if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) > std::get<0>(b);
    return std::tie(std::get<1>(a), std::get<2>(a)) < std::tie(std::get<1>(b), std::get<2>(b));
  });
  for (const auto& [count, stored, segmenter] : pairs) {
    if (taken_.count(stored) || place_.count(segmenter)) continue;
    place_[segmenter] = stored;
    taken_.insert(stored);
    identity_ = identity_ && stored == segmenter;
  }
  next_place_ = stored_ids.empty() ? 1 : *stored_ids.rbegin() + 1;
  for (const core::PlaceEdge& e : stored_edges) {
    stored_edge_of_[Unordered(e.from, e.to)] = e.id;
    stored_edges_.insert(e.id);
    next_edge_ = std::max(next_edge_, e.id + 1);
  }
}

uint64_t PlaceIdTranslation::Place(uint64_t segmenter_place) {
  if (segmenter_place == 0) return 0;
  if (auto it = place_.find(segmenter_place); it != place_.end()) return it->second;
  // The segmenter's own id when no client has seen it, so an unchanged map keeps its numbering.
  const uint64_t id = segmenter_place >= next_place_ ? segmenter_place : next_place_;
  next_place_ = id + 1;
  identity_ = identity_ && id == segmenter_place;
  place_[segmenter_place] = id;
  return id;
}

uint64_t PlaceIdTranslation::Edge(uint64_t segmenter_edge, uint64_t segmenter_from, uint64_t segmenter_to) {
  if (auto it = edge_.find(segmenter_edge); it != edge_.end()) return it->second;
  uint64_t id = 0;
  auto stored = stored_edge_of_.find(Unordered(Place(segmenter_from), Place(segmenter_to)));
  if (stored != stored_edge_of_.end() && claimed_edges_.insert(stored->second).second) {
    id = stored->second;
  } else {
    id = segmenter_edge >= next_edge_ ? segmenter_edge : next_edge_;
    next_edge_ = id + 1;
  }
  edge_[segmenter_edge] = id;
  return id;
}

std::optional<uint64_t> PlaceIdTranslation::KnownEdge(uint64_t segmenter_edge) const {
  auto it = edge_.find(segmenter_edge);
  if (it == edge_.end()) return std::nullopt;
  return it->second;
}

core::Place PlaceIdTranslation::Public(const core::Place& place) {
  core::Place p = place;
  p.id = Place(place.id);
  p.merged_into = Place(place.merged_into);
  return p;
}

core::PlaceEdge PlaceIdTranslation::Public(const core::PlaceEdge& edge) {
  core::PlaceEdge e = edge;
  e.id = Edge(edge.id, edge.from, edge.to);
  e.from = Place(edge.from);
  e.to = Place(edge.to);
  return e;
}

std::vector<PlaceIdTranslation::Retired> PlaceIdTranslation::RetiredAmong(const std::set<uint64_t>& stored_live) {
  std::vector<Retired> retired;
  for (uint64_t stored : stored_live) {
    if (taken_.count(stored)) continue;
    uint64_t best = 0, best_count = 0;
    for (auto it = shared_.lower_bound({stored, 0}); it != shared_.end() && it->first.first == stored; ++it) {
      if (it->second > best_count) {
        best_count = it->second;
        best = it->first.second;
      }
    }
    retired.push_back({stored, Place(best)});
    identity_ = false;
  }
  return retired;
}

std::vector<uint64_t> PlaceIdTranslation::UnclaimedEdges() const {
  std::vector<uint64_t> unclaimed;
  for (uint64_t id : stored_edges_) {
    if (!claimed_edges_.count(id)) unclaimed.push_back(id);
  }
  return unclaimed;
}

}  // namespace placegraph::ingest
