// The service's intake: validates every robot sample, refuses bad ones with a reason, queues
// good ones for the store, and acknowledges robots once their keyframes are committed.
// The daemon feeds it from transport threads; the store calls OnCommitted from its writer.
#ifndef PLACEGRAPH_SERVICE_INGEST_INGEST_PIPELINE_H_
#define PLACEGRAPH_SERVICE_INGEST_INGEST_PIPELINE_H_

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/ingest/ingest_statistics.h"
#include "service/ingest/mapping_worker.h"
#include "service/ingest/validation.h"
#include "storage/map_store_interface.h"

namespace placegraph::ingest {

struct IngestOptions {
  ValidationOptions validation;        // per-sample rules
  bool auto_create_maps = false;       // --auto-create-maps: unknown map ids create the map
  size_t max_pending_detections = 10000;  // detections waiting for their keyframe
  int64_t ack_min_interval_ns = 20'000'000;   // at most one ack per robot per 20 ms; Tick sends the rest
  int64_t ack_heartbeat_ns = 1'000'000'000;   // re-send the latest ack of active robots this often
  int64_t active_robot_ns = 30'000'000'000;   // a robot is active this long after its last sample
  Status Validate() const;
};

class IngestPipeline {
 public:
  using RejectSink = std::function<void(const core::Reject&)>;
  using AckSink = std::function<void(const core::Ack&)>;
  using Clock = std::function<int64_t()>;  // nanoseconds
  // Gets a copy of every keyframe, detection set, keyframe scan (keyframe_id != 0) and loop
  // closure once queued for the store, in store order per map (the mapping workers); called with
  // the pipeline's lock held, so it must only queue.
  using AcceptedSink = std::function<void(const std::string& map_id, MappingSample sample)>;

  // `store` outlives the pipeline. Sinks are called without the pipeline's lock held.
  IngestPipeline(IngestOptions options, storage::MapStoreInterface* store, RejectSink on_reject,
                 AckSink on_ack, Clock clock, AcceptedSink on_accepted = nullptr);

  // Loads known maps and committed robot progress from the store. Call once before any sample.
  Status Start();
  // From then on every sample is refused with kOverloaded (shutdown drains what was queued).
  void StopIntake();

  // Thread-safe; each validates, then queues or rejects.
  void OnKeyframe(core::Keyframe keyframe);
  void OnDetections(core::DetectionSet detections);
  void OnScan(core::Scan scan);
  void OnLoopClosure(core::LoopClosure loop_closure);

  // Store writer thread, after each commit: updates progress and acknowledges robots.
  void OnCommitted(const storage::CommittedBatch& batch);

  // Sends acks that were held back by the rate limit, and heartbeat acks. Call every ~20 ms.
  void Tick();

  // Creates a map now (committed on return). kAlreadyExists when it exists.
  Status CreateMap(const std::string& map_id);

  // Figures for the status query: robots with stored counts, reject counts, totals.
  core::MapQueryReply StatusReply() const;

 private:
  struct RobotState {
    uint64_t highest_accepted = 0;  // highest id queued or committed
    uint64_t last_committed = 0;
    uint64_t stored = 0;
    std::set<uint64_t> pending;     // queued, not yet committed
    int64_t last_ack_ns = 0;
    int64_t last_sample_ns = 0;
    bool ack_due = false;
  };
  using RobotKey = std::pair<std::string, std::string>;  // (map, robot)
  using KeyframeKey = std::tuple<std::string, std::string, uint64_t>;

  void Refuse(const std::string& map_id, const std::string& robot_id, core::SampleKind kind,
              uint64_t sample_id, Rejection rejection);
  // Known map, or created when auto_create_maps; otherwise the rejection.
  std::optional<Rejection> EnsureMapLocked(const std::string& map_id);
  // Refused while shutting down or for an unknown map; nullopt when intake may go on.
  std::optional<Rejection> IntakeRefusalLocked(const std::string& map_id);
  // Scans and loop closures: no order rule, just intake checks and the store queue.
  void AcceptUnordered(const std::string& map_id, const std::string& robot_id, core::SampleKind kind,
                       uint64_t id, const std::function<Status()>& enqueue,
                       const std::function<void()>& on_queued = nullptr);
  // Whether the robot's keyframe was accepted (queued or stored).
  bool KeyframeKnownLocked(const RobotKey& key, uint64_t keyframe_id);
  core::Ack AckLocked(const RobotKey& key, RobotState& state, int64_t now_ns);
  // Queues detections for the store, then hands a copy to the mapping sink.
  Status EnqueueDetectionsLocked(core::DetectionSet detections);
  void SettlePendingDetectionsLocked(const RobotKey& key, uint64_t accepted_id,
                                     std::vector<core::Reject>* rejects);

  const IngestOptions options_;
  storage::MapStoreInterface* const store_;
  const RejectSink on_reject_;
  const AckSink on_ack_;
  const Clock clock_;
  const AcceptedSink on_accepted_;
  IngestStatistics statistics_;

  mutable std::mutex mutex_;
  bool accepting_ = false;
  std::set<std::string> maps_;
  std::map<RobotKey, RobotState> robots_;
  std::map<KeyframeKey, core::DetectionSet> pending_detections_;
  int64_t last_heartbeat_ns_ = 0;
};

}  // namespace placegraph::ingest

#endif  // PLACEGRAPH_SERVICE_INGEST_INGEST_PIPELINE_H_
