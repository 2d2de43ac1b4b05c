// placegraphd's wiring: store, ingest pipeline, transport subscriptions and query services.
// main() builds one from DaemonOptions, runs it until a signal, then shuts it down cleanly.
#ifndef PLACEGRAPH_SERVICE_DAEMON_DAEMON_H_
#define PLACEGRAPH_SERVICE_DAEMON_DAEMON_H_

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <map>
#include <set>
#include <string>
#include <thread>

#include "service/daemon/daemon_options.h"
#include "service/daemon/edge_handler.h"
#include "service/daemon/map_query_handler.h"
#include "service/daemon/localize_handler.h"
#include "service/daemon/route_handler.h"
#include "service/ingest/ingest_pipeline.h"
#include "service/ingest/mapping_worker.h"
#include "service/mapping/edge_objects/track_association_interface.h"
#include "service/mapping/junctions/junction_classifier_interface.h"
#include "service/mapping/place_segmenter_interface.h"
#include "service/transport/transport_interface.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

class Daemon {
 public:
  // Opens the store, creates the transport and starts serving. Errors: the store's or the
  // transport's (a database of a newer schema, a DDS profile that is not loopback-only, ...).
  // `make_segmenter` makes the place segmenter of each map (null: keyframes are stored only).
  using SegmenterFactory = std::function<std::unique_ptr<mapping::PlaceSegmenterInterface>()>;
  // `classifier` (null: no junction layer) classifies the scans of every map's junction layer; it
  // is shared by the maps' workers, which call it from their threads.
  using Classifier = std::shared_ptr<const mapping::junctions::JunctionClassifierInterface>;
  static Result<std::unique_ptr<Daemon>> Start(const DaemonOptions& options,
                                               SegmenterFactory make_segmenter = nullptr,
                                               Classifier classifier = nullptr);
  ~Daemon();

  // Stops intake, commits everything accepted, acknowledges it, and closes. Idempotent.
  Status Shutdown();

 private:
  Daemon(DaemonOptions options, SegmenterFactory make_segmenter, Classifier classifier);
  // A worker for `map_id`, with a junction layer when there is a classifier.
  std::unique_ptr<ingest::MappingWorker> MakeWorker(const std::string& map_id);
  // Starts a worker for every stored map, rebuilding its place layer.
  Status StartMappingWorkers();
  // The worker of a map, made on first use (maps created while running start empty); null for an
  // imported map, which is never remapped (README "Exports").
  ingest::MappingWorker* WorkerFor(const std::string& map_id);
  // What every map's mapping worker has yet to take (status).
  uint64_t MappingQueueDepth();
  Status Init();
  void PublishEvent(core::MapEvent event);
  // Publishes `message` unless Shutdown has begun taking the transport down: the transport's
  // reader threads may still deliver samples whose refusal or ack would publish (`what` logs).
  template <typename Message>
  void PublishWhileServing(const Message& message, const char* what);
  void TickLoop();

  DaemonOptions options_;
  std::unique_ptr<storage::MapStoreInterface> store_;
  std::unique_ptr<transport::TransportInterface> transport_;
  std::shared_mutex serving_mutex_;  // held shared by a publish, exclusive to stop serving
  bool serving_ = true;              // guarded by serving_mutex_
  std::unique_ptr<ingest::IngestPipeline> pipeline_;
  std::unique_ptr<MapQueryHandler> map_queries_;
  std::unique_ptr<RouteHandler> routes_;
  std::unique_ptr<LocalizeHandler> localize_;
  std::unique_ptr<EdgeHandler> edges_;
  SegmenterFactory make_segmenter_;
  Classifier classifier_;
  // The edge objects' association model (null: the gated-bearing rule), shared by every map's worker.
  std::unique_ptr<const mapping::edge_objects::TrackAssociationInterface> track_association_;
  std::mutex workers_mutex_;
  std::map<std::string, std::unique_ptr<ingest::MappingWorker>> workers_;
  std::set<std::string> imported_maps_;  // guarded by workers_mutex_
  std::mutex events_mutex_;
  std::map<std::string, uint64_t> event_sequence_;  // per map
  std::atomic<bool> running_{false};
  std::thread ticker_;
  bool shut_down_ = false;
};

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_DAEMON_H_
