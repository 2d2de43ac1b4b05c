// The seam between placegraph and a DDS vendor: publish/subscribe on the placegraph topics and
// request/reply with client-id + sequence correlation. Daemon, client library and tools use it.
//
// How it is built: DdsTransport (dds_transport.h) implements all of it once, over a small
// per-vendor ParticipantInterface (participant_interface.h) that fastdds/ and cyclonedds/
// implement with field copies and entity creation only. The neutral pieces: the IDL bounds and
// one list of bounded fields per type (wire_bounds.h), the QoS policy (endpoint_qos.h), the
// reply cache and the service client. Adding a request/reply type takes:
//   1. the request and reply structs in idl/placegraph.idl (@final, every bound given);
//   2. one core type each (service/core/), appended to Request and Reply below (with its
//      Service value) and to WireMessage after the last request and the last reply
//      (message_dispatch.h); a VisitWireFields overload per type listing its bounded fields
//      (wire_bounds.h, with the bounds in namespace idl);
//   3. in each adapter, the wire type's name (wire_types.h) and one field-copy function per
//      direction (ToWire / FromWire in conversions);
//   4. a handler where the daemon serves it, and the service's name in transport_interface.cc.
// A topic is the same with one type (appended to TopicMessage, Topic, kTopicCount and the topic
// part of WireMessage), plus its QosClass in endpoint_qos.cc and its name in
// transport_interface.cc. The conformance suite (testing/) runs either over both vendors once it
// has a round-trip case.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_TRANSPORT_INTERFACE_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_TRANSPORT_INTERFACE_H_

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <variant>

#include "service/core/edge_queries.h"
#include "service/core/edge_state.h"
#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/core/status.h"
#include "service/transport/security_options.h"

namespace placegraph::transport {

// A sample of one of the placegraph topics; the alternative names the topic.
using TopicMessage = std::variant<core::Keyframe, core::DetectionSet, core::Scan, core::LoopClosure,
                                  core::Ack, core::Reject, core::MapEvent, core::EdgeStateReport,
                                  core::CategoryVector>;
enum class Topic {
  kKeyframes = 0, kDetections, kScans, kLoopClosures, kAcks, kRejects, kMapEvents, kEdgeStates,
  kCategoryVectors
};
inline constexpr int kTopicCount = 9;

// Request and reply of one of the query services; index i of Request pairs with index i of Reply.
using Request = std::variant<core::MapQueryRequest, core::LocalizeRequest, core::RouteRequest,
                             core::ConfigRequest, core::JunctionsRequest, core::SnapshotRequest,
                             core::ImportRequest, core::ImportPriorRequest, core::EdgeRequest>;
using Reply = std::variant<core::MapQueryReply, core::LocalizeReply, core::RouteReply,
                           core::ConfigReply, core::JunctionsReply, core::SnapshotReply,
                           core::ImportReply, core::ImportPriorReply, core::EdgeReply>;
enum class Service { kMapQuery = 0, kLocalize, kRoute, kConfig, kJunctions, kSnapshot, kImport, kImportPrior, kEdge };

// The topic a message travels on ("placegraph/v1/keyframes").
Topic TopicOf(const TopicMessage& message);
Service ServiceOf(const Request& request);
std::string TopicName(Topic topic);
std::string ServiceRequestTopicName(Service service);
std::string ServiceReplyTopicName(Service service);

struct TransportOptions {
  int domain_id = 0;  // DDS domain; each test uses its own
  // Refuse to start unless the loaded vendor profile is confined to loopback (tests, demo,
  // benchmarks). Also switched on by the environment variable PLACEGRAPH_LOOPBACK_ONLY=1.
  bool require_loopback = false;
  // KEEP_ALL writer history bound of the ingest topics (samples held until acknowledged).
  int ingest_history_limit = 200000;
  // Name shown in DDS discovery.
  std::string participant_name = "placegraph";
  // DDS Security (authentication, access control, encryption); off when no file is given.
  SecurityOptions security;
  // How often the participant announces itself; 0: the vendor profile's (Fast DDS only, Cyclone's
  // SPDP interval is configuration). A new Fast DDS participant matches a service only once that
  // service announces again, so placegraphd announces often (README "placegraph status latency").
  std::chrono::milliseconds announcement_period{0};
  Status Validate() const;
};

class TransportInterface {
 public:
  virtual ~TransportInterface() = default;

  // Publishes on the topic the message's type names, creating the writer on first use with that
  // topic's QoS (DESIGN.md). Thread-safe. Errors: kInvalidArgument when the message exceeds the
  // IDL's bounds (nothing is sent), kUnavailable when the vendor refuses the write.
  virtual Status Publish(const TopicMessage& message) = 0;

  // Creates the writer of `topic` now, so late joiners of TRANSIENT_LOCAL topics and matching
  // start before the first Publish. Thread-safe; idempotent.
  virtual Status Advertise(Topic topic) = 0;

  // Calls `handler` with every sample received on `topic`, on a transport thread, one sample at a
  // time per topic. A sample the adapter cannot convert is dropped and counted, never delivered.
  // At most one handler per topic; a second call returns kFailedPrecondition.
  virtual Status Subscribe(Topic topic, std::function<void(TopicMessage)> handler) = 0;

  // Calls `handler` with every sample received on an ingest topic (keyframes, detections, scans,
  // loop closures) that could not be decoded, naming the robot its writer announced with an
  // earlier decodable sample (empty ids when none), on a transport thread. At most one handler;
  // a second call returns kFailedPrecondition. Samples of those topics whose enums are outside
  // the IDL are delivered to the topic's handler (which refuses them by reason), not dropped.
  virtual Status SubscribeUndecodable(std::function<void(core::UndecodableSample)> handler) = 0;

  // With DDS Security (options.security): calls `handler`, on a transport thread, with every
  // sample on an ingest topic whose robot_id is not the robot its writer authenticated as (the
  // writer's partition); such a sample never reaches the topic's handler. Without security no
  // sample is checked. At most one handler; a second call returns kFailedPrecondition.
  virtual Status SubscribeIdentityMismatch(std::function<void(core::IdentityMismatch)> handler) = 0;

  // Drops from the writer history of `topic` every sample already written: called by a robot once
  // the service acknowledged all it published, so KEEP_ALL history stays bounded.
  virtual Status ReleaseHistory(Topic topic) = 0;

  // Drops the writer history of `topic` only when at least one reader is matched and every
  // sample written is acknowledged by each matched reader (at the DDS level), waiting at most
  // `max_wait` for that: for the ingest topics the service does not acknowledge itself
  // (detections, scans, loop closures). Returns whether it dropped the history. A sample written
  // concurrently from another thread may be dropped undelivered: the caller orders its writes.
  virtual Result<bool> ReleaseDeliveredHistory(Topic topic, std::chrono::milliseconds max_wait) = 0;

  // Serves `service`: `handler` runs on a transport thread for each request and its reply is sent
  // back with the request's client id and sequence number. One handler per service.
  virtual Status Serve(Service service, std::function<Reply(const Request&)> handler) = 0;

  // Sends `request` and waits for the reply that echoes this client's id and the request's
  // sequence number. Re-sends while no reply came (requests are idempotent). Thread-safe.
  // Errors: kTimeout when no service answered within `timeout`.
  virtual Result<Reply> Call(const Request& request, std::chrono::milliseconds timeout) = 0;

  // Number of remote readers matched by this participant's writer of `topic` (0 without writer).
  // Matching does not prove data flows; tests check received data instead.
  virtual int MatchedReaders(Topic topic) = 0;
};

enum class Vendor { kFastDds = 0, kCycloneDds };
Result<Vendor> ParseVendor(const std::string& name);  // "fastdds" | "cyclonedds"

// Creates the transport of `vendor`: Fast DDS 2.9 (fastdds/) or Cyclone DDS 0.10 (cyclonedds/).
// Errors: kInvalidArgument from options.Validate(), kFailedPrecondition from the loopback guard,
// kUnavailable when the vendor refuses the participant.
Result<std::unique_ptr<TransportInterface>> CreateTransport(Vendor vendor,
                                                            const TransportOptions& options);

// True when options.require_loopback is set or the environment has PLACEGRAPH_LOOPBACK_ONLY=1.
bool LoopbackRequired(const TransportOptions& options);

// The loopback guard CreateTransport applies, for programs that start DDS peers of their own
// (benchmarks): OK when loopback is not required or the profile `vendor` would load for
// options.domain_id keeps every participant on 127.0.0.1 (Fast DDS:
// FASTRTPS_DEFAULT_PROFILES_FILE, Cyclone DDS: CYCLONEDDS_URI); otherwise kFailedPrecondition
// saying what is wrong and which deploy/dds profile to load.
Status CheckLoopbackConfinement(Vendor vendor, const TransportOptions& options);

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_TRANSPORT_INTERFACE_H_
