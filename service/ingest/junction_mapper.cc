#include "service/ingest/junction_mapper.h"

#include <cstdio>
#include <set>
#include <utility>

#include "service/ingest/map_event.h"
#include "service/mapping/edge_objects/junction_layer_feed.h"

namespace placegraph::ingest {
namespace {

using Kind = core::JunctionChange::Kind;

std::string Describe(const core::JunctionInfo& j) {
  char text[160];
  std::snprintf(text, sizeof text, "junction %llu: %s at (%.1f, %.1f), %u observations, place %llu",
                static_cast<unsigned long long>(j.junction_id), std::string(core::JunctionTypeName(j.type)).c_str(),
                j.x, j.y, j.observations, static_cast<unsigned long long>(j.place_id));
  return text;
}

std::string Describe(const core::CorridorEdgeInfo& e) {
  return "corridor edge " + std::to_string(e.edge_id - core::kCorridorEdgeIdBase) + ": junction " +
         std::to_string(e.from_id) + " - junction " + std::to_string(e.to_id) + ", " +
         std::to_string(e.traversals) + " traversals";
}

}  // namespace

JunctionMapper::JunctionMapper(std::string map_id, std::unique_ptr<mapping::junction_layer::JunctionLayer> layer,
                               const mapping::edge_objects::EdgeObjectOptions& edge_objects,
                               const mapping::edge_objects::TrackAssociationInterface* association)
    : map_id_(std::move(map_id)),
      layer_(std::move(layer)),
      objects_(edge_objects, [this](uint64_t id) { return GeometryOf(id); }, association) {}

void JunctionMapper::AddScan(const core::Scan& scan) {
  std::vector<core::JunctionChange> changes = layer_->AddScan(scan);
  mapping::edge_objects::FeedLayerChanges(*layer_, changes, objects_);
  pending_.insert(pending_.end(), changes.begin(), changes.end());
}

std::optional<mapping::edge_objects::EdgeGeometry> JunctionMapper::GeometryOf(uint64_t stored_edge_id) const {
  return mapping::edge_objects::CorridorEdgeGeometry(*layer_, stored_edge_id);
}

void JunctionMapper::TakeObjectChanges(Step& step) {
  mapping::edge_objects::EdgeObjectStore::Changes changes =
      objects_.store().TakeChanges(objects_.geometry_of());
  std::map<uint64_t, std::string> per_edge;  // stored edge id -> what happened to its objects
  const auto note = [&](uint64_t edge, const std::string& what) {
    std::string& text = per_edge[edge];
    text += (text.empty() ? "" : ", ") + what;
  };
  for (const core::EdgeObject& o : changes.removed) {
    step.update.removed_edge_objects.push_back(o.object_id);
    note(o.edge_id, "object " + std::to_string(o.object_id) + " gone");
  }
  for (const core::EdgeObject& o : changes.upserted) {
    char text[96];
    std::snprintf(text, sizeof text, "object %llu (class %u) at d_n %.2f, d_e %.2f", static_cast<unsigned long long>(o.object_id),
                  unsigned{o.class_id}, o.d_n_m, o.d_e_m);
    note(o.edge_id, text);
  }
  step.update.edge_objects = std::move(changes.upserted);
  // The objects are announced with their edge: an edge event's detail names them.
  for (auto& [edge, text] : per_edge) {
    bool announced = false;
    for (core::MapEvent& e : step.events) {
      if (e.entity != core::EntityKind::kEdge || e.entity_id != edge) continue;
      announced = true;
      if (e.kind != core::EventKind::kRemoved) e.detail += "; " + text;
    }
    if (!announced && GeometryOf(edge)) {
      step.events.push_back(EventFor(map_id_, core::EntityKind::kEdge, edge, core::EventKind::kUpdated, 0,
                                     "corridor edge " + std::to_string(edge - core::kCorridorEdgeIdBase) + ": " + text));
    }
  }
}

core::JunctionInfo JunctionMapper::Info(const core::Junction& j, uint64_t place) const {
  return {j.id, j.type, j.position.x(), j.position.y(), j.observations, place};
}

core::CorridorEdgeInfo JunctionMapper::Info(const core::CorridorEdge& e) {
  return {core::kCorridorEdgeIdBase + e.id, e.from, e.to, e.length_m, e.heading_change_rad, e.traversals};
}

void JunctionMapper::TakeTimes(uint64_t layer_edge_id, Step& step) const {
  const core::TraversalTimes* times = layer_->TimesOf(layer_edge_id);
  if (times == nullptr) return;
  step.update.traversal_times.push_back(*times);
  step.update.traversal_times.back().edge_id = core::kCorridorEdgeIdBase + layer_edge_id;
}

JunctionMapper::Step JunctionMapper::TakeStep(const PlaceOf& place_of) {
  // One event per entity and step: the last word on each (created wins over a later update).
  std::map<uint64_t, std::pair<core::EventKind, uint64_t>> junctions;  // id -> (kind, merged into)
  std::map<uint64_t, core::EventKind> edges;
  for (const core::JunctionChange& c : pending_) {
    switch (c.kind) {
      case Kind::kJunctionCreated: junctions[c.id] = {core::EventKind::kCreated, 0}; break;
      case Kind::kJunctionUpdated: junctions.try_emplace(c.id, core::EventKind::kUpdated, 0); break;
      case Kind::kJunctionRemoved: junctions[c.id] = {core::EventKind::kRemoved, 0}; break;
      case Kind::kJunctionMerged: junctions[c.id] = {core::EventKind::kMerged, c.merged_into}; break;
      case Kind::kEdgeCreated: edges[c.id] = core::EventKind::kCreated; break;
      case Kind::kEdgeUpdated: edges.try_emplace(c.id, core::EventKind::kUpdated); break;
      case Kind::kEdgeRemoved: edges[c.id] = core::EventKind::kRemoved; break;
    }
  }
  pending_.clear();
  Step step;
  const std::map<uint64_t, core::Junction> live = layer_->junctions();
  for (const auto& [id, j] : live) {
    const uint64_t place = place_of(j.keyframe);
    auto stored = stored_places_.find(id);
    if (stored == stored_places_.end() || stored->second != place) junctions.try_emplace(id, core::EventKind::kUpdated, 0);
  }
  for (const auto& [id, change] : junctions) {
    const auto [kind, into] = change;
    auto it = live.find(id);
    if (it == live.end()) {
      if (!stored_places_.erase(id)) continue;  // made and gone within the step: never stored
      step.update.removed_junctions.push_back(id);
      const core::EventKind gone = kind == core::EventKind::kMerged ? kind : core::EventKind::kRemoved;
      step.events.push_back(EventFor(map_id_, core::EntityKind::kJunction, id, gone, into,
                                  "junction " + std::to_string(id) +
                                      (into ? ", merged into junction " + std::to_string(into) : ", not seen again")));
      continue;
    }
    const core::JunctionInfo info = Info(it->second, place_of(it->second.keyframe));
    const bool known = stored_places_.count(id) > 0;
    stored_places_[id] = info.place_id;
    step.update.junctions.push_back(info);
    step.events.push_back(EventFor(map_id_, core::EntityKind::kJunction, id, known ? core::EventKind::kUpdated : core::EventKind::kCreated,
                                0, Describe(info)));
  }
  for (const auto& [id, kind] : edges) {
    auto it = layer_->edges().find(id);
    const uint64_t stored_id = core::kCorridorEdgeIdBase + id;
    if (it == layer_->edges().end()) {
      step.update.removed_edges.push_back(stored_id);
      step.events.push_back(EventFor(map_id_, core::EntityKind::kEdge, stored_id, core::EventKind::kRemoved, 0,
                                  "corridor edge " + std::to_string(id)));
      continue;
    }
    const core::CorridorEdgeInfo info = Info(it->second);
    step.update.edges.push_back(info);
    TakeTimes(id, step);
    step.events.push_back(EventFor(map_id_, core::EntityKind::kEdge, stored_id, kind, 0, Describe(info)));
  }
  TakeObjectChanges(step);
  return step;
}

JunctionMapper::Step JunctionMapper::Rebuilt(const PlaceOf& place_of, const storage::StoredJunctionLayer& stored) {
  pending_.clear();
  stored_places_.clear();
  Step step;
  step.update.replaces_layer = true;
  std::map<uint64_t, core::JunctionInfo> before;
  for (const core::JunctionInfo& j : stored.junctions) before[j.junction_id] = j;
  std::map<uint64_t, core::CorridorEdgeInfo> edges_before;
  for (const core::CorridorEdgeInfo& e : stored.edges) edges_before[e.edge_id] = e;
  std::set<uint64_t> now;
  for (const auto& [id, j] : layer_->junctions()) {
    const core::JunctionInfo info = Info(j, place_of(j.keyframe));
    stored_places_[id] = info.place_id;
    step.update.junctions.push_back(info);
    now.insert(id);
    auto it = before.find(id);
    if (it != before.end() && it->second.type == info.type && it->second.place_id == info.place_id &&
        it->second.observations == info.observations) {
      continue;  // the same as clients were told
    }
    step.events.push_back(EventFor(map_id_, core::EntityKind::kJunction, id,
                                it == before.end() ? core::EventKind::kCreated : core::EventKind::kUpdated, 0,
                                Describe(info) + " (rebuild)"));
  }
  for (const auto& [id, j] : before) {
    if (!now.count(id)) {
      step.events.push_back(EventFor(map_id_, core::EntityKind::kJunction, id, core::EventKind::kRemoved, 0,
                                  "junction " + std::to_string(id) + " (rebuild)"));
    }
  }
  std::set<uint64_t> edges_now;
  for (const auto& [id, e] : layer_->edges()) {
    const core::CorridorEdgeInfo info = Info(e);
    step.update.edges.push_back(info);
    TakeTimes(id, step);
    edges_now.insert(info.edge_id);
    auto it = edges_before.find(info.edge_id);
    if (it != edges_before.end() && it->second.from_id == info.from_id && it->second.to_id == info.to_id &&
        it->second.traversals == info.traversals) {
      continue;
    }
    step.events.push_back(EventFor(map_id_, core::EntityKind::kEdge, info.edge_id,
                                it == edges_before.end() ? core::EventKind::kCreated : core::EventKind::kUpdated, 0,
                                Describe(info) + " (rebuild)"));
  }
  for (const auto& [id, e] : edges_before) {
    if (!edges_now.count(id)) {
      step.events.push_back(EventFor(map_id_, core::EntityKind::kEdge, id, core::EventKind::kRemoved, 0,
                                  "corridor edge " + std::to_string(id - core::kCorridorEdgeIdBase) + " (rebuild)"));
    }
  }
  // The layer's replacement takes every stored object with its edge: all are written again, and
  // announced only where they differ from what was stored.
  objects_.store().ForgetAnnounced();
  mapping::edge_objects::EdgeObjectStore::Changes objects = objects_.store().TakeChanges(objects_.geometry_of());
  std::map<uint64_t, core::EdgeObject> objects_before;
  for (const core::EdgeObject& o : stored.edge_objects) objects_before[o.object_id] = o;
  std::map<uint64_t, int> changed_per_edge;
  for (const core::EdgeObject& o : objects.upserted) {
    auto it = objects_before.find(o.object_id);
    if (it == objects_before.end() || !(it->second == o)) ++changed_per_edge[o.edge_id];
    if (it != objects_before.end()) objects_before.erase(it);
  }
  for (const auto& [id, o] : objects_before) ++changed_per_edge[o.edge_id];
  for (const auto& [edge, count] : changed_per_edge) {
    if (!edges_now.count(edge)) continue;  // announced removed with its objects
    step.events.push_back(EventFor(map_id_, core::EntityKind::kEdge, edge, core::EventKind::kUpdated, 0,
                                   "corridor edge " + std::to_string(edge - core::kCorridorEdgeIdBase) + ": " +
                                       std::to_string(count) + " objects changed (rebuild)"));
  }
  step.update.edge_objects = std::move(objects.upserted);
  return step;
}

}  // namespace placegraph::ingest
