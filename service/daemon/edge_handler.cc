#include "service/daemon/edge_handler.h"

#include <set>
#include <utility>

#include "service/core/log.h"
#include "service/daemon/junctions_handler.h"

namespace placegraph::daemon {
namespace {

core::EdgeReply Failure(Status status) {
  core::EdgeReply reply;
  reply.status = std::move(status);
  return reply;
}

}  // namespace

int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

EdgeHandler::EdgeHandler(storage::MapStoreInterface* store, Publish publish, RestrictionsChanged restrictions_changed)
    : store_(store), publish_(std::move(publish)), restrictions_changed_(std::move(restrictions_changed)) {}

Status EdgeHandler::MapExists(const std::string& map_id) {
  Result<std::vector<core::MapInfo>> maps = store_->ListMaps();
  if (!maps.ok()) return maps.status();
  for (const core::MapInfo& m : *maps) {
    if (m.map_id == map_id) return Status::Ok();
  }
  return NotFound("unknown map '" + map_id + "'");
}

Status EdgeHandler::KnowMap(const std::string& map_id) {
  if (blocked_.count(map_id)) return Status::Ok();
  Result<std::vector<core::EdgeState>> states = store_->ListEdgeStates(map_id);
  if (!states.ok()) return states.status();
  auto& blocked = blocked_[map_id];
  for (core::EdgeState& s : *states) {
    if (s.blocked) blocked[s.edge_id] = std::move(s);
  }
  return Status::Ok();
}

core::EdgeReply EdgeHandler::Handle(const core::EdgeRequest& request) {
  if (request.map_id.empty()) return Failure(InvalidArgument("no map given"));
  switch (request.command) {
    case core::EdgeCommand::kList: return List(request.map_id);
    case core::EdgeCommand::kBlock: return SetBlocked(request, true);
    case core::EdgeCommand::kOpen: return SetBlocked(request, false);
    case core::EdgeCommand::kRestrict: return Restrict(request, true);
    case core::EdgeCommand::kUnrestrict: return Restrict(request, false);
  }
  return Failure(InvalidArgument("unknown edge command " + std::to_string(static_cast<int>(request.command))));
}

Result<core::EdgeListing> EdgeHandler::Listing(const std::string& map_id, uint64_t edge_id) {
  Result<std::optional<storage::StoredEdge>> edge = LoadEdgeWithPrior(*store_, map_id, edge_id);
  if (!edge.ok()) return edge.status();
  if (!*edge) return NotFound("map '" + map_id + "' has no edge " + std::to_string(edge_id));
  const storage::StoredEdge& e = **edge;
  core::EdgeListing l;
  l.edge_id = edge_id;
  l.from_kind = e.from_kind;
  l.from_id = e.from_id;
  l.to_kind = e.to_kind;
  l.to_id = e.to_id;
  l.length_m = e.length_m;
  l.traversals = e.traversals;
  l.blocked = e.blocked;
  return l;
}

void EdgeHandler::Announce(const std::string& map_id, uint64_t edge_id, std::string detail) {
  PG_LOG(kInfo) << "map " << map_id << ": " << detail;
  core::MapEvent e;
  e.map_id = map_id;
  e.entity = core::EntityKind::kEdge;
  e.entity_id = edge_id;
  e.kind = core::EventKind::kUpdated;
  e.detail = std::move(detail);
  publish_(std::move(e));
}

core::EdgeReply EdgeHandler::SetBlocked(const core::EdgeRequest& request, bool blocked) {
  core::EdgeReply reply;
  std::string detail;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (Status s = MapExists(request.map_id); !s.ok()) return Failure(s);
    Result<core::EdgeListing> listing = Listing(request.map_id, request.edge_id);
    if (!listing.ok()) return Failure(listing.status());
    if (Status s = KnowMap(request.map_id); !s.ok()) return Failure(s);
    core::EdgeState state{request.edge_id, blocked, request.reason,
                          request.robot_id.empty() ? "cli" : request.robot_id, NowNs(), listing->traversals};
    if (Status s = store_->SetEdgeState(request.map_id, state); !s.ok()) return Failure(s);
    auto& map_blocked = blocked_[request.map_id];
    if (blocked) {
      map_blocked[request.edge_id] = state;
    } else {
      map_blocked.erase(request.edge_id);
    }
    listing->blocked = blocked;
    listing->reason = state.reason;
    listing->changed_by = state.changed_by;
    listing->changed_ns = state.changed_ns;
    reply.edges.push_back(*listing);
    detail = "edge " + std::to_string(request.edge_id) + (blocked ? " blocked" : " open") + " by " + state.changed_by;
    if (!state.reason.empty()) detail += ": " + state.reason;
  }
  Announce(request.map_id, request.edge_id, std::move(detail));
  return reply;
}

bool EdgeHandler::Holds(const std::string& map_id, uint64_t edge_id, bool blocked, const std::string& reason,
                        const std::string& by) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!KnowMap(map_id).ok()) return false;
  const auto& map_blocked = blocked_[map_id];
  auto it = map_blocked.find(edge_id);
  if (!blocked) return it == map_blocked.end();
  return it != map_blocked.end() && it->second.changed_by == by && it->second.reason == reason;
}

EdgeHandler::ReportOutcome EdgeHandler::Report(const core::EdgeStateReport& report) {
  core::EdgeRequest request;
  request.command = report.blocked ? core::EdgeCommand::kBlock : core::EdgeCommand::kOpen;
  request.map_id = report.map_id;
  request.edge_id = report.edge_id;
  request.robot_id = report.robot_id;
  request.reason = report.reason;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (Status s = MapExists(report.map_id); !s.ok()) {
      return {s.code() == ErrorCode::kNotFound ? core::RejectReason::kUnknownMap : core::RejectReason::kOverloaded,
              s.message()};
    }
  }
  // A repeat of what is stored (but the store is read again below, so an edit in between counts).
  if (Holds(report.map_id, report.edge_id, report.blocked, report.reason, report.robot_id)) {
    Result<core::EdgeListing> listing = Listing(report.map_id, report.edge_id);
    if (listing.ok()) return {};
  }
  const core::EdgeReply reply = SetBlocked(request, report.blocked);
  if (reply.status.ok()) return {};
  return {reply.status.code() == ErrorCode::kNotFound ? core::RejectReason::kUnknownEdge : core::RejectReason::kOverloaded,
          reply.status.message()};
}

core::EdgeReply EdgeHandler::Restrict(const core::EdgeRequest& request, bool restricted) {
  if (request.robot_id.empty()) return Failure(InvalidArgument("a restriction needs the robot it is for (--robot)"));
  core::EdgeReply reply;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (Status s = MapExists(request.map_id); !s.ok()) return Failure(s);
    Result<core::EdgeListing> listing = Listing(request.map_id, request.edge_id);
    if (!listing.ok()) return Failure(listing.status());
    Status s = restricted ? store_->SetEdgeRestriction(request.map_id,
                                                       {request.edge_id, request.robot_id, request.reason, NowNs()})
                          : store_->RemoveEdgeRestriction(request.map_id, request.robot_id, request.edge_id);
    if (!s.ok()) return Failure(s);
    reply.edges.push_back(*listing);
    if (restricted) reply.restrictions.push_back({request.edge_id, request.robot_id, request.reason});
  }
  restrictions_changed_(request.map_id);
  std::string detail = "edge " + std::to_string(request.edge_id) + (restricted ? " restricted for " : " unrestricted for ") +
                       request.robot_id;
  if (restricted && !request.reason.empty()) detail += ": " + request.reason;
  Announce(request.map_id, request.edge_id, std::move(detail));
  return reply;
}

core::EdgeReply EdgeHandler::List(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = MapExists(map_id); !s.ok()) return Failure(s);
  Result<std::vector<core::EdgeState>> states = store_->ListEdgeStates(map_id);
  if (!states.ok()) return Failure(states.status());
  Result<std::vector<core::EdgeRestriction>> restrictions = store_->ListEdgeRestrictions(map_id);
  if (!restrictions.ok()) return Failure(restrictions.status());
  Result<std::vector<core::TraversalTimes>> times = store_->ListEdgeTraversalTimes(map_id);
  if (!times.ok()) return Failure(times.status());
  std::map<uint64_t, core::EdgeListing> edges;
  auto edge = [&](uint64_t id) -> core::EdgeListing* {
    auto it = edges.find(id);
    if (it != edges.end()) return &it->second;
    Result<core::EdgeListing> l = Listing(map_id, id);
    if (!l.ok()) return nullptr;  // said of an edge the layer no longer holds: not listed
    return &edges.emplace(id, *l).first->second;
  };
  for (const core::EdgeState& s : *states) {
    if (core::EdgeListing* l = edge(s.edge_id)) {
      l->blocked = s.blocked;
      l->reason = s.reason;
      l->changed_by = s.changed_by;
      l->changed_ns = s.changed_ns;
    }
  }
  core::EdgeReply reply;
  for (const core::EdgeRestriction& r : *restrictions) {
    edge(r.edge_id);
    reply.restrictions.push_back({r.edge_id, r.robot_id, r.reason});
  }
  for (const core::TraversalTimes& t : *times) {
    if (core::EdgeListing* l = edge(t.edge_id)) {
      l->timed_traversals = t.count;
      l->mean_s = t.MeanS();
      l->p50_s = t.QuantileS(0.5);
      l->p90_s = t.QuantileS(0.9);
    }
  }
  for (auto& [id, l] : edges) reply.edges.push_back(std::move(l));
  return reply;
}

void EdgeHandler::OnMapEvent(const core::MapEvent& event) {
  if (event.entity != core::EntityKind::kEdge || event.kind == core::EventKind::kRemoved) return;
  std::string detail;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (Status s = KnowMap(event.map_id); !s.ok()) return;
    auto& map_blocked = blocked_[event.map_id];
    auto it = map_blocked.find(event.entity_id);
    if (it == map_blocked.end()) return;
    Result<std::optional<storage::StoredEdge>> edge = LoadEdgeWithPrior(*store_, event.map_id, event.entity_id);
    if (!edge.ok() || !*edge || (*edge)->traversals <= it->second.traversals_at_change) return;
    const core::EdgeState opened{event.entity_id, false, "traversed by a robot", "traversal", NowNs(), (*edge)->traversals};
    if (Status s = store_->SetEdgeState(event.map_id, opened); !s.ok()) {
      PG_LOG(kWarning) << "map " << event.map_id << ": edge " << event.entity_id << " not reopened: " << s.ToString();
      return;
    }
    map_blocked.erase(it);
    detail = "edge " + std::to_string(event.entity_id) + " open: traversed by a robot (" +
             std::to_string((*edge)->traversals) + " traversals)";
  }
  Announce(event.map_id, event.entity_id, std::move(detail));
}

}  // namespace placegraph::daemon
