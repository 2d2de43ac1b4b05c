// The service's intake: validates every robot sample, refuses bad ones with a reason, queues
// good ones for the store, and acknowledges robots once their keyframes are committed.
// The daemon feeds it from transport threads; the store calls OnCommitted from its writer.
#ifndef PLACEGRAPH_SERVICE_INGEST_INGEST_PIPELINE_H_
#define PLACEGRAPH_SERVICE_INGEST_INGEST_PIPELINE_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/ingest/held_samples.h"
#include "service/ingest/ingest_statistics.h"
#include "service/ingest/mapping_worker.h"
#include "service/ingest/validation.h"
#include "storage/map_store_interface.h"

namespace placegraph::ingest {

struct IngestOptions {
  ValidationOptions validation;        // per-sample rules
  bool auto_create_maps = false;       // --auto-create-maps: unknown map ids create the map
  // Samples (detections, scans, loop closures) waiting for their keyframe, in all and from one
  // robot, in number and in memory (the DDS topics are read apart, so a fast robot's scans may
  // run a thousand keyframes ahead of its keyframes: measured with placegraph-sim).
  HeldSamples::Bounds max_pending;
  // A sample waits for its keyframe until the robot whose keyframe it is has sent none for this
  // long (and it waited that long), then is refused as unknown_keyframe: a robot that never sends
  // keyframes cannot make the service hold anything for ever, and one whose keyframes lag (a
  // backlog after a restart) settles its samples as they come.
  std::chrono::milliseconds max_keyframe_wait{30000};
  // How long an accepted detection set is remembered in memory to tell a replay (the same set
  // again: ignored) from a different set (duplicate_detections); older ones are read back from the
  // store.
  int64_t recent_detections_ns = 60'000'000'000;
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

  // Thread-safe; each validates, then queues or rejects. A detection set, keyframe scan or loop
  // closure whose keyframe has not arrived is held for it (IngestOptions bounds how long and how
  // many); a repeated detection set equal to the accepted one is a replay and ignored, a
  // different one is refused (duplicate_detections): the keyframe was segmented with the first.
  void OnKeyframe(core::Keyframe keyframe);
  void OnDetections(core::DetectionSet detections);
  void OnScan(core::Scan scan);
  void OnLoopClosure(core::LoopClosure loop_closure);
  // A keyframe's classifier vector, held for its keyframe like detections; refused as
  // bad_category_vector unless it has one finite, non-negative entry per category of its map's
  // list summing to 1. The first vector of a keyframe stands (a repeat is stored as nothing).
  void OnCategoryVector(core::CategoryVector vector);

  // Store writer thread, after each commit: updates progress and acknowledges robots.
  void OnCommitted(const storage::CommittedBatch& batch);

  // A sample a transport could not decode, from a writer that announced `robot_id` in `map_id`
  // with an earlier sample (both empty when it announced none): refused as undecodable when the
  // robot is known, counted per writer either way. Thread-safe.
  void OnUndecodable(const core::UndecodableSample& sample);

  // A robot sample refused outside the pipeline (an edge state report, the daemon's edge state
  // intake): counted by reason and rejected like the pipeline's own. Thread-safe.
  void RefuseSample(const std::string& map_id, const std::string& robot_id, core::SampleKind kind, uint64_t sample_id,
                    Rejection rejection) {
    Refuse(map_id, robot_id, kind, sample_id, std::move(rejection));
  }

  // With DDS Security, a sample whose robot_id is not the robot its writer authenticated as:
  // refused as robot_identity_mismatch (counted for the robot it claims), nothing stored.
  // Thread-safe.
  void OnIdentityMismatch(const core::IdentityMismatch& sample);

  // Sends acks that were held back by the rate limit, and heartbeat acks; refuses held samples
  // whose keyframe did not come in time. Call every ~20 ms.
  void Tick();

  // Creates a map now (committed on return) with its place categories (mapping::CheckMapCategories;
  // empty: the default list). kAlreadyExists when it exists, kInvalidArgument naming a broken rule.
  Status CreateMap(const std::string& map_id, const core::MapCategories& categories = {});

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
    int64_t last_keyframe_ns = 0;  // when a keyframe of the robot was last accepted
    bool ack_due = false;
  };
  using RobotKey = std::pair<std::string, std::string>;  // (map, robot)
  using KeyframeKey = std::tuple<std::string, std::string, uint64_t>;

  void Refuse(const std::string& map_id, const std::string& robot_id, core::SampleKind kind,
              uint64_t sample_id, Rejection rejection);
  void RefuseAll(const std::vector<core::Reject>& rejects);
  // Publishes acks in order, skipping one lower than what the robot was already told (acks are
  // made under the lock but sent outside it, by several threads).
  void SendAcks(const std::vector<core::Ack>& acks);
  // Settles one held sample now that its keyframe arrived (or the robot moved past it).
  void SettleLocked(HeldSample held, bool keyframe_arrived, std::vector<core::Reject>* rejects);
  // Queues an accepted detection set, a replay ignored, a different repeat refused.
  std::optional<Rejection> AcceptDetectionsLocked(core::DetectionSet detections);
  // Digest of the detection set already accepted for the keyframe, if any.
  std::optional<uint64_t> AcceptedDetectionsLocked(const KeyframeKey& key);
  std::optional<Rejection> AcceptScanLocked(core::Scan scan);
  std::optional<Rejection> AcceptLoopClosureLocked(core::LoopClosure loop_closure);
  std::optional<Rejection> AcceptCategoryVectorLocked(core::CategoryVector vector);
  // The length of the map's category list (read from the store once per map); 0 when unknown.
  size_t CategoryCountLocked(const std::string& map_id);
  // Holds a sample for its keyframe, or the reason it cannot be held.
  std::optional<Rejection> HoldLocked(const std::string& map_id, const std::string& robot_id,
                                      uint64_t keyframe_id, HeldPayload payload);
  int64_t WaitNs() const {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(options_.max_keyframe_wait).count();
  }
  // The robot already moved past `keyframe_id` without it arriving.
  bool KeyframeMissedLocked(const RobotKey& key, uint64_t keyframe_id);
  // Known map, or created when auto_create_maps; otherwise the rejection.
  std::optional<Rejection> EnsureMapLocked(const std::string& map_id);
  // Refused while shutting down or for an unknown map; nullopt when intake may go on.
  std::optional<Rejection> IntakeRefusalLocked(const std::string& map_id);
  // Whether the robot's keyframe was accepted (queued or stored).
  bool KeyframeKnownLocked(const RobotKey& key, uint64_t keyframe_id);
  core::Ack AckLocked(const RobotKey& key, RobotState& state, int64_t now_ns);
  // Queues detections for the store, then hands a copy to the mapping sink.
  Status EnqueueDetectionsLocked(core::DetectionSet detections);
  void SettleHeldLocked(const RobotKey& key, uint64_t accepted_id,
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
  std::map<std::string, size_t> category_counts_;  // by map, as CategoryCountLocked read them
  std::map<RobotKey, RobotState> robots_;
  HeldSamples held_;
  std::vector<core::Reject> released_;  // held samples let go for newer ones; Tick refuses them
  struct RecentDetections {
    uint64_t digest = 0;
    int64_t accepted_ns = 0;
  };
  std::map<KeyframeKey, RecentDetections> recent_detections_;
  int64_t last_heartbeat_ns_ = 0;

  std::mutex ack_mutex_;  // serializes SendAcks; taken without mutex_ held
  std::map<RobotKey, std::pair<uint64_t, uint64_t>> acked_;  // (last id, stored) last sent
};

}  // namespace placegraph::ingest

#endif  // PLACEGRAPH_SERVICE_INGEST_INGEST_PIPELINE_H_
