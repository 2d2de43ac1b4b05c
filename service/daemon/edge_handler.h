// Answers the `edge` service (`placegraph edge ...`): marks a map's edges blocked or open and
// restricts them per robot in the store, announces each change as a map event, and reopens a
// blocked edge once a robot traverses it. Daemon feeds it every map event and serves it.
#ifndef PLACEGRAPH_SERVICE_DAEMON_EDGE_HANDLER_H_
#define PLACEGRAPH_SERVICE_DAEMON_EDGE_HANDLER_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>

#include "service/core/edge_queries.h"
#include "service/core/edge_state.h"
#include "service/core/service_messages.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

class EdgeHandler {
 public:
  using Publish = std::function<void(core::MapEvent)>;
  using RestrictionsChanged = std::function<void(const std::string& map_id)>;
  // `store` outlives the handler. `publish` announces a change (it may call OnMapEvent back);
  // `restrictions_changed` tells the route handler a map's restrictions were edited.
  EdgeHandler(storage::MapStoreInterface* store, Publish publish, RestrictionsChanged restrictions_changed);

  // Runs one command. Errors in the reply: kNotFound for an unknown map or edge, kInvalidArgument
  // for a bad request (no robot to restrict, ...); nothing is stored then. Thread-safe.
  core::EdgeReply Handle(const core::EdgeRequest& request);

  // A robot's edge state report (placegraph/v1/edge_states), applied as `edge block|open` with
  // the robot as changed_by; one that says what is stored already (a replay of the robot's
  // history after a restart) changes and announces nothing. kRejectNone when applied or a
  // repeat, else why it was refused (unknown_map, unknown_edge) and a sentence. Thread-safe.
  struct ReportOutcome {
    core::RejectReason refused = core::RejectReason::kNone;
    std::string message;
  };
  ReportOutcome Report(const core::EdgeStateReport& report);

  // A map event: when it names a blocked edge whose traversal count rose since it was blocked,
  // a robot drove it, so it is reopened (stored, announced). Thread-safe; never called with a
  // lock of this handler held, so publishing from here may come back.
  void OnMapEvent(const core::MapEvent& event);

 private:
  // Loads the map's blocked edges once. Caller holds mutex_.
  Status KnowMap(const std::string& map_id);
  Status MapExists(const std::string& map_id);
  core::EdgeReply SetBlocked(const core::EdgeRequest& request, bool blocked);
  // Whether the stored state of the edge is `blocked` already, by `by` for `reason` when blocked.
  bool Holds(const std::string& map_id, uint64_t edge_id, bool blocked, const std::string& reason, const std::string& by);
  core::EdgeReply Restrict(const core::EdgeRequest& request, bool restricted);
  core::EdgeReply List(const std::string& map_id);
  Result<core::EdgeListing> Listing(const std::string& map_id, uint64_t edge_id);
  void Announce(const std::string& map_id, uint64_t edge_id, std::string detail);

  storage::MapStoreInterface* const store_;
  const Publish publish_;
  const RestrictionsChanged restrictions_changed_;
  std::mutex mutex_;  // guards blocked_ and serializes the store's read-modify-writes
  // Per map, its blocked edges as stored (maps loaded so far).
  std::map<std::string, std::map<uint64_t, core::EdgeState>> blocked_;
};

// System-clock nanoseconds, as edge states store them.
int64_t NowNs();

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_EDGE_HANDLER_H_
