#include "service/daemon/map_query_handler.h"

#include <algorithm>
#include <chrono>

#include "service/daemon/resident_memory.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::daemon {
namespace {

// A corridor can border more places than a reply lists: the reply keeps the first ones and says
// how many there are, rather than failing the whole page at the transport.
void FitToReply(core::PlaceInfo& place) {
  place.neighbour_count = static_cast<uint32_t>(place.neighbours.size());
  place.robot_count = static_cast<uint32_t>(place.robots.size());
  if (place.neighbours.size() > transport::idl::kMaxPlaceNeighbours) {
    place.neighbours.resize(transport::idl::kMaxPlaceNeighbours);
  }
  if (place.robots.size() > transport::idl::kMaxPlaceRobots) place.robots.resize(transport::idl::kMaxPlaceRobots);
}

// Keeps the `limit` rows first by `before`, in the order they had (by map and robot).
template <typename Row, typename Before>
void KeepFirst(std::vector<Row>& rows, size_t limit, Before before) {
  if (rows.size() <= limit) return;
  std::vector<size_t> order(rows.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return before(rows[a], rows[b]); });
  order.resize(limit);
  std::sort(order.begin(), order.end());
  std::vector<Row> kept;
  kept.reserve(limit);
  for (size_t i : order) kept.push_back(std::move(rows[i]));
  rows = std::move(kept);
}

core::MapQueryReply Failed(Status status) {
  core::MapQueryReply reply;
  reply.status = std::move(status);
  return reply;
}

int64_t WallNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

MapQueryHandler::MapQueryHandler(storage::MapStoreInterface* store,
                                 ingest::IngestPipeline* pipeline, EventSink on_event,
                                 uint32_t default_tail, uint32_t max_tail)
    : store_(store),
      pipeline_(pipeline),
      on_event_(std::move(on_event)),
      default_tail_(default_tail),
      max_tail_(max_tail) {}

core::MapQueryReply MapQueryHandler::Handle(const core::MapQueryRequest& request) {
  core::MapQueryReply reply;
  switch (request.kind) {
    case core::MapQueryKind::kStatus: reply = StatusReport(); break;
    case core::MapQueryKind::kListMaps: reply = ListMaps(); break;
    case core::MapQueryKind::kCreateMap: reply = CreateMap(request); break;
    case core::MapQueryKind::kListKeyframes: reply = ListKeyframes(request); break;
    case core::MapQueryKind::kListPlaces: reply = ListPlaces(request); break;
    case core::MapQueryKind::kGetPlace: reply = GetPlace(request); break;
    default: reply = Failed(InvalidArgument("unknown map query kind")); break;
  }
  reply.service_time_ns = WallNowNs();
  reply.uptime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  return reply;
}

core::MapQueryReply MapQueryHandler::StatusReport() {
  core::MapQueryReply reply = pipeline_->StatusReply();
  reply.resident_bytes = ResidentBytes();
  // As a place's neighbours: more robots or reject pairs than one reply lists are listed in part
  // (the most recently seen robots, the largest counts) and counted, not a failed status.
  reply.robot_count = static_cast<uint32_t>(reply.robots.size());
  reply.reject_pair_count = static_cast<uint32_t>(reply.reject_counts.size());
  KeepFirst(reply.robots, transport::idl::kMaxRobots,
            [](const core::RobotStatus& a, const core::RobotStatus& b) { return a.last_seen_ns > b.last_seen_ns; });
  KeepFirst(reply.reject_counts, transport::idl::kMaxRejectCounts,
            [](const core::RejectCount& a, const core::RejectCount& b) { return a.count > b.count; });
  return reply;
}

core::MapQueryReply MapQueryHandler::ListMaps() {
  auto maps = store_->ListMaps();
  if (!maps.ok()) return Failed(maps.status());
  core::MapQueryReply reply;
  reply.maps = std::move(maps).value();
  return reply;
}

core::MapQueryReply MapQueryHandler::CreateMap(const core::MapQueryRequest& request) {
  Status s = pipeline_->CreateMap(request.map_id, {request.categories, request.category_prior});
  if (!s.ok()) return Failed(std::move(s));
  core::MapEvent event;
  event.map_id = request.map_id;
  event.entity = core::EntityKind::kMap;
  event.kind = core::EventKind::kCreated;
  event.detail = "map '" + request.map_id + "' created";
  on_event_(std::move(event));
  return ListMaps();
}

Status MapQueryHandler::CheckMapExists(const std::string& map_id) {
  auto maps = store_->ListMaps();
  if (!maps.ok()) return maps.status();
  const bool found = std::any_of(maps->begin(), maps->end(),
                                 [&](const core::MapInfo& m) { return m.map_id == map_id; });
  return found ? Status::Ok() : NotFound("map '" + map_id + "' does not exist");
}

core::MapQueryReply MapQueryHandler::ListKeyframes(const core::MapQueryRequest& request) {
  if (Status s = CheckMapExists(request.map_id); !s.ok()) return Failed(std::move(s));
  if (request.robot_id.empty()) return Failed(InvalidArgument("robot id is required"));
  const uint32_t limit = request.limit == 0 ? default_tail_ : std::min(request.limit, max_tail_);
  // entity_id pages back: only keyframes with lower ids (0: from the newest).
  auto keyframes = store_->TailKeyframes(request.map_id, request.robot_id, limit, request.entity_id);
  if (!keyframes.ok()) return Failed(keyframes.status());
  core::MapQueryReply reply;
  reply.keyframes = std::move(keyframes).value();
  return reply;
}

core::MapQueryReply MapQueryHandler::ListPlaces(const core::MapQueryRequest& request) {
  // A page: the places with ids above entity_id (by id), as many as one reply carries.
  auto places = store_->ListPlaces(request.map_id, request.entity_id, transport::idl::kMaxPlaces);
  if (!places.ok()) return Failed(places.status());
  core::MapQueryReply reply;
  reply.places = std::move(places).value();
  for (core::PlaceInfo& p : reply.places) FitToReply(p);
  return reply;
}

core::MapQueryReply MapQueryHandler::GetPlace(const core::MapQueryRequest& request) {
  // The one-place page from just below the id.
  auto places = store_->ListPlaces(request.map_id, request.entity_id == 0 ? 0 : request.entity_id - 1, 1);
  if (!places.ok()) return Failed(places.status());
  for (core::PlaceInfo& p : *places) {
    if (p.place_id != request.entity_id) continue;
    core::MapQueryReply reply;
    FitToReply(p);
    reply.places.push_back(std::move(p));
    return reply;
  }
  return Failed(NotFound("place " + std::to_string(request.entity_id) + " not found in map '" +
                         request.map_id + "'"));
}

}  // namespace placegraph::daemon
