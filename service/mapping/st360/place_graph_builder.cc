#include "service/mapping/st360/place_graph_builder.h"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <utility>

namespace placegraph::mapping::st360 {

using Kind = core::PlaceChange::Kind;

uint64_t PlaceGraphBuilder::CreatePlace(ChangeLog& log) {
  const uint64_t id = next_place_++;
  places_[id].id = id;
  state_[id];
  merged_into_.resize(id + 1, 0);
  log.Add(Kind::kPlaceCreated, id);
  return id;
}

void PlaceGraphBuilder::AddKeyframe(uint64_t place, const core::KeyframeRef& keyframe, uint32_t seq,
                                    const Eigen::Vector2d& position, const ClassCounts& objects, ChangeLog& log) {
  assert(IsLive(place));
  core::Place& p = places_[place];
  PlaceState& s = state_[place];
  p.keyframes.push_back(keyframe);
  s.seqs.push_back(seq);
  s.position_sum += position;
  p.centroid = s.position_sum / static_cast<double>(p.keyframes.size());
  p.extent.extend(position);
  p.robots.insert(keyframe.robot_id);
  for (const ClassCount& c : objects.entries()) {
    p.object_counts[c.class_id] = std::max(p.object_counts[c.class_id], c.count);
    ++p.object_sightings[c.class_id];
  }
  log.Add(Kind::kPlaceUpdated, place);
}

void PlaceGraphBuilder::AddObjects(uint64_t place, const ClassCounts& objects, ChangeLog& log) {
  assert(IsLive(place));
  core::Place& p = places_[place];
  bool changed = false;
  for (const ClassCount& c : objects.entries()) {
    ++p.object_sightings[c.class_id];
    if (c.count > p.object_counts[c.class_id]) {
      p.object_counts[c.class_id] = c.count;
    }
    changed = true;
  }
  if (changed) log.Add(Kind::kPlaceUpdated, place);
}

void PlaceGraphBuilder::Traverse(uint64_t from, uint64_t to, ChangeLog& log) {
  assert(IsLive(from) && IsLive(to) && from != to);
  const auto key = std::minmax(from, to);
  auto it = edge_between_.find(key);
  if (it != edge_between_.end()) {
    core::PlaceEdge& e = edges_[it->second];
    ++e.traversals;
    RefreshLength(e);
    log.Add(Kind::kEdgeUpdated, e.id);
    return;
  }
  const uint64_t id = next_edge_++;
  core::PlaceEdge& e = edges_[id];
  e.id = id;
  e.from = key.first;
  e.to = key.second;
  e.kind = core::EdgeKind::kTraversed;
  e.traversals = 1;
  RefreshLength(e);
  edge_between_[key] = id;
  state_[from].edges.insert(id);
  state_[to].edges.insert(id);
  log.Add(Kind::kEdgeCreated, id);
}

void PlaceGraphBuilder::Merge(uint64_t source, uint64_t target, ChangeLog& log) {
  assert(IsLive(source) && IsLive(target) && source != target);
  core::Place& s = places_[source];
  core::Place& t = places_[target];
  PlaceState& ss = state_[source];
  PlaceState& ts = state_[target];

  t.keyframes.insert(t.keyframes.end(), s.keyframes.begin(), s.keyframes.end());
  ts.seqs.insert(ts.seqs.end(), ss.seqs.begin(), ss.seqs.end());
  ss.seqs = {};
  ts.position_sum += ss.position_sum;
  t.centroid = ts.position_sum / static_cast<double>(std::max<size_t>(1, t.keyframes.size()));
  if (!s.extent.isEmpty()) t.extent.extend(s.extent);
  for (size_t c = 0; c < t.object_counts.size(); ++c) {
    t.object_counts[c] = std::max(t.object_counts[c], s.object_counts[c]);
    t.object_sightings[c] += s.object_sightings[c];
  }
  t.robots.insert(s.robots.begin(), s.robots.end());
  log.Add(Kind::kPlaceUpdated, target);

  s.merged_into = merged_into_[source] = target;
  log.Add(Kind::kPlaceMerged, source, target);
  for (uint64_t a : ss.absorbed) {
    places_[a].merged_into = merged_into_[a] = target;
    log.Add(Kind::kPlaceMerged, a, target);
  }
  ts.absorbed.push_back(source);
  ts.absorbed.insert(ts.absorbed.end(), ss.absorbed.begin(), ss.absorbed.end());
  ss.absorbed.clear();

  const std::set<uint64_t> moving = std::exchange(ss.edges, {});
  for (uint64_t edge_id : moving) {
    core::PlaceEdge& e = edges_[edge_id];
    const uint64_t other = e.from == source ? e.to : e.from;
    edge_between_.erase({e.from, e.to});
    if (other == target) {
      state_[target].edges.erase(edge_id);
      RemoveEdge(edge_id, log);
      continue;
    }
    const auto key = std::minmax(target, other);
    if (auto twin = edge_between_.find(key); twin != edge_between_.end()) {
      core::PlaceEdge& survivor = edges_[twin->second];
      survivor.traversals += e.traversals;
      survivor.blocked = survivor.blocked || e.blocked;
      log.Add(Kind::kEdgeUpdated, survivor.id);
      state_[other].edges.erase(edge_id);
      RemoveEdge(edge_id, log);
      continue;
    }
    e.from = key.first;
    e.to = key.second;
    edge_between_[key] = edge_id;
    ts.edges.insert(edge_id);
    log.Add(Kind::kEdgeUpdated, edge_id);
  }
  RefreshLengths(target, log);  // the survivor's centroid moved
}

uint64_t PlaceGraphBuilder::Split(uint64_t place, const std::set<uint32_t>& moving,
                                  const std::function<Eigen::Vector2d(uint32_t)>& position,
                                  const std::function<const ClassCounts&(uint32_t)>& objects, ChangeLog& log) {
  assert(IsLive(place));
  const uint64_t split = CreatePlace(log);  // before the references: it may grow state_
  core::Place& p = places_[place];
  PlaceState& s = state_[place];
  // The split-off keyframes joined lately: look for them from the back only.
  std::vector<std::pair<core::KeyframeRef, uint32_t>> moved;
  for (size_t i = s.seqs.size(); i-- > 0 && moved.size() < moving.size();) {
    if (moving.count(s.seqs[i]) == 0) continue;
    moved.emplace_back(p.keyframes[i], s.seqs[i]);
    p.keyframes.erase(p.keyframes.begin() + static_cast<std::ptrdiff_t>(i));
    s.seqs.erase(s.seqs.begin() + static_cast<std::ptrdiff_t>(i));
  }
  std::reverse(moved.begin(), moved.end());
  assert(moved.size() == moving.size() && !s.seqs.empty());
  if (s.seqs.size() <= kExactSplitKeyframes) {
    // Small enough to compute everything again from what it keeps.
    const std::vector<core::KeyframeRef> kept_keyframes = std::exchange(p.keyframes, {});
    const std::vector<uint32_t> kept_seqs = std::exchange(s.seqs, {});
    s.position_sum = Eigen::Vector2d::Zero();
    p.extent.setEmpty();
    p.robots.clear();
    p.object_counts.fill(0);
    p.object_sightings.fill(0);
    for (size_t i = 0; i < kept_seqs.size(); ++i) {
      AddKeyframe(place, kept_keyframes[i], kept_seqs[i], position(kept_seqs[i]), objects(kept_seqs[i]), log);
    }
  } else {
    // Sums come apart exactly; maxima, the extent and the robots stay (an over-estimate) but for
    // classes no kept keyframe saw.
    for (const auto& [keyframe, seq] : moved) {
      s.position_sum -= position(seq);
      for (const ClassCount& c : objects(seq).entries()) {
        if (--p.object_sightings[c.class_id] == 0) p.object_counts[c.class_id] = 0;
      }
    }
    p.centroid = s.position_sum / static_cast<double>(p.keyframes.size());
    log.Add(Kind::kPlaceUpdated, place);
  }
  for (const auto& [keyframe, seq] : moved) AddKeyframe(split, keyframe, seq, position(seq), objects(seq), log);
  RefreshLengths(place, log);
  return split;
}

uint64_t PlaceGraphBuilder::Live(uint64_t place) const {
  if (place == 0) return 0;
  // merged_into always names a live place (Merge re-points the absorbed), so one hop suffices.
  assert(place < merged_into_.size());
  const uint64_t into = merged_into_[place];
  return into == 0 ? place : into;
}

bool PlaceGraphBuilder::IsLive(uint64_t place) const {
  return place != 0 && place < merged_into_.size() && merged_into_[place] == 0;
}

std::vector<uint64_t> PlaceGraphBuilder::Neighbours(uint64_t place) const {
  std::vector<uint64_t> result;
  for (uint64_t edge_id : state_.at(place).edges) {
    const core::PlaceEdge& e = edges_.at(edge_id);
    result.push_back(e.from == place ? e.to : e.from);
  }
  std::sort(result.begin(), result.end());
  return result;
}

void PlaceGraphBuilder::RemoveEdge(uint64_t edge_id, ChangeLog& log) {
  edges_.erase(edge_id);
  log.Add(Kind::kEdgeRemoved, edge_id);
}

void PlaceGraphBuilder::RefreshLength(core::PlaceEdge& edge) {
  edge.length_m = (places_[edge.from].centroid - places_[edge.to].centroid).norm();
}

void PlaceGraphBuilder::RefreshLengths(uint64_t place, ChangeLog& log) {
  for (uint64_t edge_id : state_[place].edges) {
    core::PlaceEdge& e = edges_[edge_id];
    const double before = e.length_m;
    RefreshLength(e);
    if (e.length_m != before) log.Add(Kind::kEdgeUpdated, edge_id);
  }
}

}  // namespace placegraph::mapping::st360
