#include "service/daemon/route_handler.h"

#include <cassert>
#include <cstdio>

#include "service/core/log.h"
#include "service/daemon/junctions_handler.h"
#include "service/mapping/routing/localizable_cost.h"
#include "service/mapping/routing/route_directions.h"
#include "service/mapping/routing/route_goal.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::daemon {
namespace {

namespace routing = mapping::routing;
using core::RouteError;

core::RouteReply Failure(RouteError error, Status status) {
  core::RouteReply reply;
  reply.error = error;
  reply.status = std::move(status);
  return reply;
}

Status StatusOf(RouteError error, std::string message) {
  switch (error) {
    case RouteError::kBadPose:
    case RouteError::kBadRequest: return InvalidArgument(std::move(message));
    case RouteError::kCostUnavailable: return FailedPrecondition(std::move(message));
    default: return NotFound(std::move(message));
  }
}

std::array<uint32_t, core::kObjectClassCount> CountsOf(const core::PlaceInfo& place) {
  std::array<uint32_t, core::kObjectClassCount> counts{};
  for (const core::ObjectCount& o : place.objects) {
    if (o.class_id < core::kObjectClassCount) counts[o.class_id] = o.count;
  }
  return counts;
}

Eigen::AlignedBox2d ExtentOf(double min_x, double min_y, double max_x, double max_y) {
  return Eigen::AlignedBox2d(Eigen::Vector2d(min_x, min_y), Eigen::Vector2d(max_x, max_y));
}

routing::EdgeUpdate UpdateOf(const storage::StoredEdge& e) {
  return {e.id, {e.from_kind, e.from_id}, {e.to_kind, e.to_id}, e.length_m, e.blocked};
}

}  // namespace

RouteHandler::RouteHandler(storage::MapStoreInterface* store, routing::RouteOptions options,
                           SeparationSource separations)
    : store_(store), options_(options), separations_(std::move(separations)) {
  assert(options_.Validate().ok());
}

void RouteHandler::OnMapEvent(const core::MapEvent& event) {
  std::lock_guard<std::mutex> lock(pending_mutex_);
  Pending& p = pending_[event.map_id];
  switch (event.entity) {
    case core::EntityKind::kPlace: p.places.insert(event.entity_id); break;
    case core::EntityKind::kJunction: p.junctions.insert(event.entity_id); break;
    case core::EntityKind::kEdge: p.edges.insert(event.entity_id); break;
    case core::EntityKind::kMap: break;
  }
}

void RouteHandler::OnPriorLayerReplaced(const std::string& map_id) { RoutesOf(map_id).reload = true; }

void RouteHandler::OnEdgeNotesChanged(const std::string& map_id) { RoutesOf(map_id).notes_stale = true; }

Status RouteHandler::LoadNotes(const std::string& map_id, MapRoutes& routes) {
  Result<std::vector<core::EdgeRestriction>> restrictions = store_->ListEdgeRestrictions(map_id);
  if (!restrictions.ok()) return restrictions.status();
  Result<std::vector<core::TraversalTimes>> times = store_->ListEdgeTraversalTimes(map_id);
  if (!times.ok()) return times.status();
  std::map<std::string, std::set<uint64_t>> restricted;
  for (const core::EdgeRestriction& r : *restrictions) restricted[r.robot_id].insert(r.edge_id);
  for (const auto& [robot, edges] : routes.restricted) {
    if (!restricted.count(robot)) routes.graph.SetRestrictions(robot, {});
  }
  for (const auto& [robot, edges] : restricted) routes.graph.SetRestrictions(robot, edges);
  routes.restricted = std::move(restricted);
  routes.mean_time_s.clear();
  for (const core::TraversalTimes& t : *times) {
    if (t.count > 0) routes.mean_time_s[t.edge_id] = t.MeanS();
  }
  return Status::Ok();
}

RouteHandler::MapRoutes& RouteHandler::RoutesOf(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(maps_mutex_);
  auto& routes = maps_[map_id];
  if (!routes) routes = std::make_unique<MapRoutes>();
  return *routes;
}

Status RouteHandler::Load(const std::string& map_id, MapRoutes& routes) {
  {
    // What happened before this read is in it; what happens after is noted again.
    std::lock_guard<std::mutex> lock(pending_mutex_);
    pending_.erase(map_id);
  }
  // The prior (import-grid) folded in, so a route answers before any robot has driven.
  Result<storage::StoredJunctionLayer> junctions = ListJunctionLayerWithPrior(*store_, map_id);
  if (!junctions.ok()) return junctions.status();
  Result<std::vector<storage::StoredPlace>> places = store_->ListStoredPlaces(map_id);
  if (!places.ok()) return places.status();
  Result<std::vector<core::PlaceEdge>> edges = store_->ListPlaceEdges(map_id);
  if (!edges.ok()) return edges.status();
  routing::RouteGraph& g = routes.graph;
  for (const storage::StoredPlace& p : *places) {
    if (p.merged_into == 0) g.UpsertPlace(p.id, p.centroid, p.extent, p.category, p.object_counts);
  }
  for (const core::PlaceEdge& e : *edges) {
    g.UpsertEdge({e.id, {core::NodeKind::kPlace, e.from}, {core::NodeKind::kPlace, e.to}, e.length_m, e.blocked});
  }
  for (const core::JunctionInfo& j : junctions->junctions) g.UpsertJunction(j.junction_id, j.type, {j.x, j.y}, j.place_id);
  for (const core::CorridorEdgeInfo& e : junctions->edges) {
    g.UpsertEdge({e.edge_id, {core::NodeKind::kJunction, e.from_id}, {core::NodeKind::kJunction, e.to_id}, e.length_m, false});
  }
  // Blocked as robots and people marked it (edge_states), which the layers' rows do not hold.
  Result<std::vector<core::EdgeState>> states = store_->ListEdgeStates(map_id);
  if (!states.ok()) return states.status();
  for (const core::EdgeState& s : *states) g.SetBlocked(s.edge_id, s.blocked);
  g.Compact();
  routes.loaded = true;
  routes.notes_stale = true;
  PG_LOG(kInfo) << "route graph of map " << map_id << ": " << g.live_nodes() << " nodes, " << g.live_edges() << " edges";
  return Status::Ok();
}

Status RouteHandler::ApplyPending(const std::string& map_id, MapRoutes& routes) {
  Pending p;
  {
    std::lock_guard<std::mutex> lock(pending_mutex_);
    auto it = pending_.find(map_id);
    if (it == pending_.end()) return Status::Ok();
    p = std::move(it->second);
    pending_.erase(it);
  }
  routing::RouteGraph& g = routes.graph;
  for (uint64_t id : p.places) {
    Result<std::vector<core::PlaceInfo>> page = store_->ListPlaces(map_id, id - 1, 1);
    if (!page.ok()) return page.status();
    if (page->empty() || page->front().place_id != id || page->front().merged_into_id != 0) {
      g.RemoveNode({core::NodeKind::kPlace, id});
      continue;
    }
    const core::PlaceInfo& place = page->front();
    g.UpsertPlace(id, {place.centroid_x, place.centroid_y}, ExtentOf(place.min_x, place.min_y, place.max_x, place.max_y),
                  place.category, CountsOf(place));
  }
  for (uint64_t id : p.junctions) {
    Result<std::optional<core::JunctionInfo>> j = store_->LoadJunction(map_id, id);
    if (!j.ok()) return j.status();
    if (!*j) {
      g.RemoveNode({core::NodeKind::kJunction, id});
    } else {
      g.UpsertJunction(id, (*j)->type, {(*j)->x, (*j)->y}, (*j)->place_id);
    }
  }
  // A corridor edge's event may carry a new timed traversal (the junction layer stores it with
  // the edge): the learned times are read again with the restrictions.
  if (!p.edges.empty()) routes.notes_stale = true;
  for (uint64_t id : p.edges) {
    Result<std::optional<storage::StoredEdge>> e = LoadEdgeWithPrior(*store_, map_id, id);
    if (!e.ok()) return e.status();
    if (!*e) {
      g.RemoveEdge(id);
    } else {
      g.UpsertEdge(UpdateOf(**e));
    }
  }
  return Status::Ok();
}

core::RouteReply RouteHandler::Handle(const core::RouteRequest& request) {
  if (request.cost == core::RouteCost::kLocalizable && !separations_) {
    return Failure(RouteError::kCostUnavailable,
                   FailedPrecondition("localizable cost needs the localization layer, which this service "
                                      "runs without; use cost length or time"));
  }
  if (request.from_by != core::RouteEndKind::kNode && request.from_by != core::RouteEndKind::kPose) {
    return Failure(RouteError::kBadRequest, InvalidArgument("a route starts at a node or a pose, not a category or class"));
  }
  MapRoutes& routes = RoutesOf(request.map_id);
  std::lock_guard<std::mutex> lock(routes.mutex);
  if (routes.reload.exchange(false)) {
    routes.graph = routing::RouteGraph{};
    routes.loaded = false;
  }
  if (!routes.loaded) {
    if (Status s = Load(request.map_id, routes); !s.ok()) {
      if (s.code() == ErrorCode::kNotFound) {
        return Failure(RouteError::kUnknownMap, NotFound("unknown map '" + request.map_id + "'"));
      }
      return Failure(RouteError::kNone, s);
    }
  }
  if (Status s = ApplyPending(request.map_id, routes); !s.ok()) return Failure(RouteError::kNone, s);
  if (routes.notes_stale.exchange(false)) {
    if (Status s = LoadNotes(request.map_id, routes); !s.ok()) {
      routes.notes_stale = true;
      return Failure(RouteError::kNone, s);
    }
  }
  return Route(request, routes);
}

core::RouteReply RouteHandler::Route(const core::RouteRequest& request, MapRoutes& routes) {
  const routing::RouteGraph& g = routes.graph;
  routing::RouteEnd from, to;
  from.by = request.from_by;
  from.node = {request.from_kind, request.from_id};
  from.pose = {request.from_x, request.from_y};
  to.by = request.to_by;
  to.node = {request.to_kind, request.to_id};
  to.pose = {request.to_x, request.to_y};
  to.category = request.to_category;
  to.object_class = request.to_class;
  const routing::ResolvedEnd source = routing::ResolveEnd(g, from, options_);
  if (!source.ok()) return Failure(source.error, StatusOf(source.error, "from: " + source.message));
  const routing::ResolvedEnd goal = routing::ResolveEnd(g, to, options_);
  if (!goal.ok()) return Failure(goal.error, StatusOf(goal.error, "to: " + goal.message));

  routing::SearchQuery query;
  query.source = source.nodes[0];
  query.goals = goal.nodes;
  query.avoid_blocked = request.avoid_blocked;
  query.cost_per_metre = request.cost == core::RouteCost::kTime ? 1.0 / options_.nominal_speed_mps : 1.0;
  query.restricted = request.robot_id.empty() ? nullptr : g.RestrictionsOf(request.robot_id);
  // Time: the fleet's learned mean where an edge has one, length at nominal speed elsewhere.
  std::vector<double> learned;
  if (request.cost == core::RouteCost::kTime && !routes.mean_time_s.empty()) {
    learned.assign(g.edges().size(), -1.0);
    for (const auto& [id, mean_s] : routes.mean_time_s) {
      if (auto e = g.EdgeIndexOf(id)) learned[*e] = mean_s;
    }
    query.edge_costs = &learned;
  }
  // Localizable: corridors by how well W tells their traversal apart (localizable_cost.h).
  std::vector<double> localizable;
  if (request.cost == core::RouteCost::kLocalizable) {
    Result<std::shared_ptr<const std::unordered_map<uint64_t, double>>> separations = separations_(request.map_id);
    if (!separations.ok()) return Failure(RouteError::kNone, separations.status());
    localizable = routing::LocalizableEdgeCosts(g, **separations, options_.localizability_weight);
    query.edge_costs = &localizable;
  }
  for (const core::RouteNodeRef& n : request.avoid_nodes) {
    auto index = g.IndexOf({n.kind, n.id});
    if (!index) {
      return Failure(RouteError::kUnknownNode,
                     NotFound("avoid: unknown node " + routing::NodeName({n.kind, n.id})));
    }
    query.avoid_nodes.push_back(*index);
  }
  for (uint64_t id : request.avoid_edges) {
    auto index = g.EdgeIndexOf(id);
    if (!index) return Failure(RouteError::kBadRequest, InvalidArgument("avoid: unknown edge " + std::to_string(id)));
    query.avoid_edges.push_back(*index);
  }
  std::optional<routing::SearchPath> path = routes.search.Find(g, query);
  const std::string from_name = routing::NodeName(g.nodes()[source.nodes[0]].ref);
  if (!path) {
    std::string what = "no route from " + from_name + " to ";
    what += goal.nodes.size() == 1 ? routing::NodeName(g.nodes()[goal.nodes[0]].ref)
                                   : std::to_string(goal.nodes.size()) + " places";
    if (request.avoid_blocked && g.blocked_edges() > 0) what += " avoiding blocked edges";
    return Failure(RouteError::kNoRoute, NotFound(what));
  }
  if (path->nodes.size() > transport::idl::kMaxRouteSteps) {
    return Failure(RouteError::kBadRequest,
                   InvalidArgument("route of " + std::to_string(path->nodes.size()) + " nodes is longer than a reply holds (" +
                                   std::to_string(transport::idl::kMaxRouteSteps) + ")"));
  }
  core::RouteReply reply;
  reply.length_m = path->length_m;
  reply.cost = path->cost;
  reply.steps = routing::Directions(g, *path, options_, transport::idl::kInstructionLength);
  return reply;
}

}  // namespace placegraph::daemon
