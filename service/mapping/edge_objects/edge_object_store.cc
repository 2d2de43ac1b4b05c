#include "service/mapping/edge_objects/edge_object_store.h"

#include <cassert>

#include "service/mapping/edge_objects/track_association_interface.h"

namespace placegraph::mapping::edge_objects {

EdgeObjectStore::EdgeObjectStore(const EdgeObjectOptions& options) : options_(options) {
  assert(options_.Validate().ok());
}

void EdgeObjectStore::AddPass(const EdgeGeometry& edge, int8_t travel_sign, const std::vector<PassObject>& objects) {
  std::vector<uint64_t> on_edge;
  for (const auto& [id, o] : objects_) {
    if (o.edge_id == edge.edge_id) on_edge.push_back(id);
  }
  const auto pairs = GreedyPairs(on_edge.size(), objects.size(), [&](size_t s, size_t p) -> std::optional<double> {
    const Object& stored = objects_.at(on_edge[s]);
    if (stored.class_id != objects[p].class_id) return std::nullopt;
    const double distance = (stored.position - objects[p].position).norm();
    if (distance > options_.merge_radius_m) return std::nullopt;
    return distance;
  });
  std::vector<bool> matched_stored(on_edge.size()), matched_pass(objects.size());
  const auto mark_seen = [&](Object& o) {
    // The flags follow the reference junction they were set against (an edge may swap its ends).
    const bool away = (o.reference == edge.from_id) == (travel_sign > 0);
    (away ? o.seen_away : o.seen_towards) = true;
  };
  for (const auto& [s, p] : pairs) {
    matched_stored[s] = matched_pass[p] = true;
    Object& o = objects_.at(on_edge[s]);
    o.position += (objects[p].position - o.position) / static_cast<double>(o.observations + 1);
    ++o.observations;
    o.missed_passes = 0;
    mark_seen(o);
  }
  for (size_t s = 0; s < on_edge.size(); ++s) {
    if (matched_stored[s]) continue;
    Object& o = objects_.at(on_edge[s]);
    const bool away = (o.reference == edge.from_id) == (travel_sign > 0);
    const bool visible = away ? o.seen_away || !o.seen_towards : o.seen_towards || !o.seen_away;
    if (!visible) continue;  // seen only the other way: this pass could not miss it
    if (++o.missed_passes > static_cast<uint32_t>(options_.max_missed_passes)) objects_.erase(on_edge[s]);
  }
  for (size_t p = 0; p < objects.size(); ++p) {
    if (matched_pass[p]) continue;
    Object o;
    o.edge_id = edge.edge_id;
    o.class_id = objects[p].class_id;
    o.position = objects[p].position;
    o.reference = edge.from_id;
    o.observations = 1;
    mark_seen(o);
    objects_.emplace(next_id_++, o);
  }
}

void EdgeObjectStore::RemoveEdge(uint64_t edge_id) {
  std::erase_if(objects_, [&](const auto& entry) { return entry.second.edge_id == edge_id; });
}

std::optional<core::EdgeObject> EdgeObjectStore::AsEdgeObject(uint64_t id, const Object& o,
                                                              const EdgeGeometryOf& geometry_of) const {
  const std::optional<EdgeGeometry> edge = geometry_of(o.edge_id);
  if (!edge) return std::nullopt;
  const std::optional<EdgePlacement> at = PlaceOnEdge(*edge, o.position);
  if (!at) return std::nullopt;
  const bool swapped = o.reference != edge->from_id && o.reference == edge->to_id;
  const int8_t flag = swapped ? VisibilityFlag(o.seen_towards, o.seen_away) : VisibilityFlag(o.seen_away, o.seen_towards);
  return core::EdgeObject{id, o.edge_id, o.class_id, edge->from_id, at->d_n_m, at->d_e_m, flag, o.observations,
                          o.missed_passes};
}

std::vector<core::EdgeObject> EdgeObjectStore::Objects(const EdgeGeometryOf& geometry_of) const {
  std::vector<core::EdgeObject> out;
  for (const auto& [id, o] : objects_) {
    if (std::optional<core::EdgeObject> e = AsEdgeObject(id, o, geometry_of)) out.push_back(*e);
  }
  return out;
}

EdgeObjectStore::Changes EdgeObjectStore::TakeChanges(const EdgeGeometryOf& geometry_of) {
  Changes changes;
  std::map<uint64_t, core::EdgeObject> now;
  for (const core::EdgeObject& e : Objects(geometry_of)) now.emplace(e.object_id, e);
  for (const auto& [id, e] : now) {
    auto it = announced_.find(id);
    if (it == announced_.end() || !(it->second == e)) changes.upserted.push_back(e);
  }
  for (const auto& [id, e] : announced_) {
    if (!now.count(id)) changes.removed.push_back(e);
  }
  announced_ = std::move(now);
  return changes;
}

}  // namespace placegraph::mapping::edge_objects
