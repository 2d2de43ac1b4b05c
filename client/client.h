// placegraph::Client: how robots, the CLI, the simulator and the tests talk to placegraphd.
// Robot side: publish samples and track acks/rejects. Query side: blocking request/reply calls.
#ifndef PLACEGRAPH_CLIENT_CLIENT_H_
#define PLACEGRAPH_CLIENT_CLIENT_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <condition_variable>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph {

struct ClientOptions {
  transport::Vendor vendor = transport::Vendor::kFastDds;  // --dds
  int domain_id = 0;                                       // --domain
  std::chrono::milliseconds request_timeout{3000};         // per query call
  bool require_loopback = false;  // refuse a DDS profile that is not loopback-only
  std::string participant_name = "placegraph-client";
  // Subscribe to acks and rejects (the robot side needs them). The CLI publishes nothing and
  // skips them: no endpoints to match, and no copy of every robot's acks while a fleet ingests.
  bool robot_feedback = true;
  // DDS Security identity (transport::LoadSecurityDirectory); empty: no DDS Security.
  transport::SecurityOptions security;
  Status Validate() const;
};

class Client {
 public:
  static Result<std::unique_ptr<Client>> Create(const ClientOptions& options);
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  // ---- robot side. Samples stay in DDS history (RELIABLE, KEEP_ALL, TRANSIENT_LOCAL) until the
  // service acknowledges them (keyframes) or DDS has delivered them to every matched reader (the
  // rest), so a restarted service catches up by itself. Thread-safe; the writes are serialised,
  // and at most once in 256 keyframes one waits up to 0.6 s while history is released.
  Status PublishKeyframe(const core::Keyframe& keyframe);
  Status PublishDetections(const core::DetectionSet& detections);
  Status PublishScan(const core::Scan& scan);
  Status PublishLoopClosure(const core::LoopClosure& loop_closure);
  // An edge the robot found blocked (or open again): routes avoid a blocked edge once the service
  // applies it (a map event tells; a refused report comes back as a reject of kind edge_state).
  // Not acknowledged: its history is released once delivered, as detections' is.
  Status PublishEdgeState(const core::EdgeStateReport& report);
  // A keyframe's scene classifier vector (one probability per category of the map's list).
  Status PublishCategoryVector(const core::CategoryVector& vector);

  // Highest keyframe id the service acknowledged for (map, robot); 0 when none.
  uint64_t LastAcked(const std::string& map_id, const std::string& robot_id) const;
  // Blocks until every keyframe published through this client is acknowledged or rejected.
  // Errors: kTimeout, naming how many keyframes are still unacknowledged.
  Status WaitForAcks(std::chrono::milliseconds timeout);
  // Blocks until the detections, scans and loop closures published through this client have
  // reached every matched service reader (acknowledged at the DDS level: the service acknowledges
  // keyframes only), and releases their history. A robot that stops right after WaitForAcks would
  // otherwise lose those still in flight. Errors: kTimeout naming the topic not delivered.
  Status WaitForDelivery(std::chrono::milliseconds timeout);
  // Rejects received so far (of every robot: the topic is shared), oldest first, last 10,000.
  std::vector<core::Reject> Rejects() const;
  // Called on a transport thread for every ack / reject addressed to any robot.
  void OnAck(std::function<void(const core::Ack&)> callback);
  void OnReject(std::function<void(const core::Reject&)> callback);
  // Subscribes to map events (TRANSIENT_LOCAL: the daemon's last 10,000 events arrive first).
  Status OnMapEvent(std::function<void(const core::MapEvent&)> callback);

  // ---- queries. kTimeout when no service answers within options.request_timeout; otherwise the
  // reply's own status (kNotFound for an unknown map, ...).
  Result<core::MapQueryReply> MapQuery(const core::MapQueryRequest& request);
  Result<core::MapQueryReply> GetStatus();
  Result<core::MapQueryReply> ListMaps();
  // With the map's place categories and their prior (empty: the default list, uniform).
  Result<core::MapQueryReply> CreateMap(const std::string& map_id, const core::MapCategories& categories = {});
  // The last `limit` keyframes of the robot with ids below `before_id` (0: the newest), oldest first.
  Result<core::MapQueryReply> TailKeyframes(const std::string& map_id, const std::string& robot_id,
                                            uint32_t limit, uint64_t before_id = 0);
  // One page of the map's places: those with ids above `after_id`, by id, as many as one reply
  // carries (QueryAllPlaces in map_layer_query.h reads them all).
  Result<core::MapQueryReply> ListPlaces(const std::string& map_id, uint64_t after_id = 0);
  Result<core::MapQueryReply> GetPlace(const std::string& map_id, uint64_t place_id);
  // The paths of the map's junction layer the robot most likely travelled (README "Localize"). A
  // refusal the daemon answered is the reply itself, its status and LocalizeError set, so a robot
  // can act on the error code; the result's own error is the transport's (kTimeout, kUnavailable,
  // a request over the IDL's bounds).
  Result<core::LocalizeReply> Localize(const core::LocalizeRequest& request);
  Result<core::RouteReply> Route(const core::RouteRequest& request);
  // The options the daemon runs with (`placegraph config`), in --print-config's order.
  Result<core::ConfigReply> GetConfig();
  // The map's junctions and corridor edges (`placegraph junctions`); kNotFound for an unknown map.
  Result<core::JunctionsReply> GetJunctions(const std::string& map_id);
  // One chunk of a map snapshot (snapshot_id 0: the daemon takes a new one); ReadMapSnapshot in
  // client/snapshot_transfer.h fetches them all. kNotFound: unknown map or expired snapshot.
  Result<core::SnapshotReply> GetSnapshotChunk(const core::SnapshotRequest& request);
  // Sends one chunk of a snapshot to restore as a new map (SendMapSnapshot sends them all).
  Result<core::ImportReply> SendImportChunk(const core::ImportRequest& request);
  // Stores a building's prior junction layer (placegraph import-grid) as the map's prior,
  // replacing its earlier one; the daemon creates the map when missing. Errors: the daemon's
  // (INVALID_ARGUMENT naming the broken rule), kTimeout, kUnavailable.
  Result<core::ImportPriorReply> ImportPrior(const core::ImportPriorRequest& request);
  // placegraph edge: block, open, restrict, unrestrict or list a map's edges.
  Result<core::EdgeReply> Edge(const core::EdgeRequest& request);

  transport::TransportInterface& transport() { return *transport_; }

 private:
  Client(ClientOptions options, std::unique_ptr<transport::TransportInterface> transport);
  void HandleAck(const core::Ack& ack);
  void HandleReject(const core::Reject& reject);
  size_t UnsettledRobotsLocked() const;  // robots whose last published keyframe is not settled
  // Drops the keyframe history once everything is acked and at least kReleaseEvery are held,
  // and then the detections, scans and loop closures DDS has delivered to every reader. Call with
  // publish_mutex_ held (it takes mutex_ itself, unlike the *Locked helpers), before a keyframe
  // is written and when WaitForAcks settles.
  void ReleaseSettledHistory();
  // Drops `topic`'s history if DDS delivered all of it within `max_wait`; else keeps it in
  // undelivered_ for a later try. Call with publish_mutex_ held.
  void ReleaseDelivered(transport::Topic topic, std::chrono::milliseconds max_wait);

  // Keyframe history is released once everything is acked and at least this many are held.
  static constexpr size_t kReleaseEvery = 256;
  // How long a release waits for DDS to deliver the last detections, scans or loop closures: a
  // few heartbeat periods (100 ms), once per kReleaseEvery keyframes at most.
  static constexpr std::chrono::milliseconds kDeliveryWait{200};
  static constexpr size_t kMaxRejectsKept = 10000;

  using RobotKey = std::pair<std::string, std::string>;  // (map id, robot id)
  ClientOptions options_;
  std::unique_ptr<transport::TransportInterface> transport_;
  std::mutex publish_mutex_;  // orders every write against history release
  bool closing_ = false;      // guarded by publish_mutex_: the destructor has begun
  std::set<transport::Topic> written_;  // guarded by publish_mutex_: the topics written on
  // Guarded by publish_mutex_: topics whose delivered history a release could not drop yet (DDS
  // had not delivered within kDeliveryWait); retried, without waiting, before each later write.
  std::set<transport::Topic> undelivered_;
  mutable std::mutex mutex_;    // guards everything below
  size_t unreleased_ = 0;       // keyframes written since the last history release
  std::condition_variable acked_;
  std::map<RobotKey, uint64_t> last_published_;  // keyframe ids this client published
  std::map<RobotKey, uint64_t> last_acked_;
  std::map<RobotKey, uint64_t> last_rejected_;   // rejected keyframes count as settled
  std::vector<core::Reject> rejects_;
  std::function<void(const core::Ack&)> ack_callback_;
  std::function<void(const core::Reject&)> reject_callback_;
};

}  // namespace placegraph

#endif  // PLACEGRAPH_CLIENT_CLIENT_H_
