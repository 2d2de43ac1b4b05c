#include "service/daemon/daemon.h"

#include <chrono>
#include <memory>

#include "service/core/log.h"
#include "service/daemon/config_handler.h"
#include "service/daemon/edge_handler.h"
#include "service/daemon/edge_state_intake.h"
#include "service/daemon/imported_map.h"
#include "service/daemon/junctions_handler.h"
#include "service/daemon/localize_handler.h"
#include "service/daemon/track_association_model.h"
#include "service/daemon/map_import_handler.h"
#include "service/daemon/snapshot_handler.h"
#include "service/daemon/route_handler.h"
#include "service/daemon/prior_junctions_handler.h"
#include "storage/sqlite/create_sqlite_map_store.h"

namespace placegraph::daemon {
namespace {

int64_t SteadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

Result<std::unique_ptr<Daemon>> Daemon::Start(const DaemonOptions& options,
                                              SegmenterFactory make_segmenter, Classifier classifier) {
  if (Status s = options.Validate(); !s.ok()) return s;
  // The --print-config text, so a log shows what every run was told.
  PG_LOG(kInfo) << "placegraphd options:\n" << options::FormatConfig(DescribeDaemonOptions(options));
  if (make_segmenter && !classifier) PG_LOG(kInfo) << "junction layer disabled: no junction classifier";
  std::unique_ptr<Daemon> daemon(new Daemon(options, std::move(make_segmenter), std::move(classifier)));
  if (daemon->classifier_) daemon->track_association_ = LoadTrackAssociationModel(options.junction_model);
  if (Status s = daemon->Init(); !s.ok()) return s;
  return daemon;
}

Daemon::Daemon(DaemonOptions options, SegmenterFactory make_segmenter, Classifier classifier)
    : options_(std::move(options)), make_segmenter_(std::move(make_segmenter)), classifier_(std::move(classifier)) {}

std::unique_ptr<ingest::MappingWorker> Daemon::MakeWorker(const std::string& map_id) {
  std::unique_ptr<mapping::junction_layer::JunctionLayer> junctions;
  if (classifier_) junctions = std::make_unique<mapping::junction_layer::JunctionLayer>(options_.junctions, classifier_.get());
  // A list the store cannot give (it was checked when the map was made) leaves the default one.
  Result<core::MapCategories> categories = store_->LoadMapCategories(map_id);
  if (!categories.ok() || !mapping::CheckMapCategories(*categories).ok()) categories = core::MapCategories{};
  return std::make_unique<ingest::MappingWorker>(
      map_id, make_segmenter_(), store_.get(), [this](core::MapEvent e) { PublishEvent(std::move(e)); },
      ingest::RebuildOptions{}, std::move(junctions), ingest::ArrivalOrderOptions{}, track_association_.get(),
      *categories);
}

Status Daemon::StartMappingWorkers() {
  if (!make_segmenter_) return Status::Ok();
  auto maps = store_->ListMaps();
  if (!maps.ok()) return maps.status();
  for (const core::MapInfo& m : *maps) {
    Result<std::optional<std::string>> imported = ImportedFrom(*store_, m.map_id);
    if (!imported.ok()) return imported.status();
    if (imported->has_value()) {
      std::lock_guard<std::mutex> lock(workers_mutex_);
      imported_maps_.insert(m.map_id);
      continue;
    }
    auto worker = MakeWorker(m.map_id);
    if (Status s = worker->Rebuild(); !s.ok()) return s;
    worker->Start();
    std::lock_guard<std::mutex> lock(workers_mutex_);
    workers_[m.map_id] = std::move(worker);
  }
  return Status::Ok();
}

uint64_t Daemon::MappingQueueDepth() {
  std::lock_guard<std::mutex> lock(workers_mutex_);
  uint64_t depth = 0;
  for (auto& [map_id, worker] : workers_) depth += worker->QueueDepth();
  return depth;
}

ingest::MappingWorker* Daemon::WorkerFor(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(workers_mutex_);
  if (imported_maps_.contains(map_id)) return nullptr;
  auto& worker = workers_[map_id];
  if (!worker) {
    worker = MakeWorker(map_id);
    worker->Start();
  }
  return worker.get();
}

Daemon::~Daemon() { Shutdown(); }

Status Daemon::Init() {
  auto store = storage::CreateSqliteMapStore(options_.store);
  if (!store.ok()) return store.status();
  store_ = std::move(store).value();
  localize_ = std::make_unique<LocalizeHandler>(store_.get(), options_.localize);
  routes_ = std::make_unique<RouteHandler>(store_.get(), mapping::routing::RouteOptions{},
                                           [this](const std::string& map_id) { return localize_->EdgeSeparations(map_id); });
  edges_ = std::make_unique<EdgeHandler>(
      store_.get(), [this](core::MapEvent e) { PublishEvent(std::move(e)); },
      [this](const std::string& map_id) { routes_->OnEdgeNotesChanged(map_id); });

  auto transport = transport::CreateTransport(options_.vendor, options_.transport);
  if (!transport.ok()) return transport.status();
  transport_ = std::move(transport).value();

  pipeline_ = std::make_unique<ingest::IngestPipeline>(
      options_.ingest, store_.get(),
      [this](const core::Reject& r) {
        PG_LOG(kDebug) << "reject " << r.robot_id << ": " << r.message;
        PublishWhileServing(r, "reject");
      },
      [this](const core::Ack& a) {
        PublishWhileServing(a, "ack");
      },
      SteadyNowNs,
      make_segmenter_ ? ingest::IngestPipeline::AcceptedSink(
                            [this](const std::string& map_id, ingest::MappingSample sample) {
                              // Stored but not mapped in an imported map.
                              if (ingest::MappingWorker* worker = WorkerFor(map_id)) worker->Submit(std::move(sample));
                            })
                      : nullptr);
  store_->SetCommitCallback(
      [this](const storage::CommittedBatch& batch) { pipeline_->OnCommitted(batch); });
  if (Status s = pipeline_->Start(); !s.ok()) return s;
  if (Status s = StartMappingWorkers(); !s.ok()) return s;

  map_queries_ = std::make_unique<MapQueryHandler>(
      store_.get(), pipeline_.get(), [this](core::MapEvent e) { PublishEvent(std::move(e)); },
      options_.default_tail, options_.max_tail);

  using transport::Topic;
  for (Topic t : {Topic::kAcks, Topic::kRejects, Topic::kMapEvents}) {
    if (Status s = transport_->Advertise(t); !s.ok()) return s;
  }
  Status s = transport_->Serve(transport::Service::kMapQuery, [this](const transport::Request& r) {
    const auto& request = std::get<core::MapQueryRequest>(r);
    core::MapQueryReply reply = map_queries_->Handle(request);
    if (request.kind == core::MapQueryKind::kStatus) reply.mapping_queue = MappingQueueDepth();
    return transport::Reply(std::move(reply));
  });
  if (!s.ok()) return s;
  s = transport_->Serve(transport::Service::kLocalize, [this](const transport::Request& r) {
    return transport::Reply(localize_->Handle(std::get<core::LocalizeRequest>(r)));
  });
  if (!s.ok()) return s;
  s = transport_->Serve(transport::Service::kRoute, [this](const transport::Request& r) {
    return transport::Reply(routes_->Handle(std::get<core::RouteRequest>(r)));
  });
  if (!s.ok()) return s;
  s = transport_->Serve(transport::Service::kConfig,
                        [config = ConfigHandler(DescribeDaemonOptions(options_))](
                            const transport::Request& r) {
                          return transport::Reply(
                              config.Handle(std::get<core::ConfigRequest>(r)));
                        });
  if (!s.ok()) return s;
  s = transport_->Serve(transport::Service::kJunctions,
                        [junctions = JunctionsHandler(store_.get())](const transport::Request& r) {
                          return transport::Reply(junctions.Handle(std::get<core::JunctionsRequest>(r)));
                        });
  if (!s.ok()) return s;
  s = transport_->Serve(transport::Service::kSnapshot,
                        [snapshots = std::make_shared<SnapshotHandler>(store_.get())](const transport::Request& r) {
                          return transport::Reply(snapshots->Handle(std::get<core::SnapshotRequest>(r)));
                        });
  if (!s.ok()) return s;
  auto imports = std::make_shared<MapImportHandler>(store_.get(), [this](const std::string& map_id) {
    std::lock_guard<std::mutex> lock(workers_mutex_);
    imported_maps_.insert(map_id);
  });
  s = transport_->Serve(transport::Service::kImport, [imports](const transport::Request& r) {
    return transport::Reply(imports->Handle(std::get<core::ImportRequest>(r)));
  });
  if (!s.ok()) return s;
  s = transport_->Serve(transport::Service::kEdge, [this](const transport::Request& r) {
    return transport::Reply(edges_->Handle(std::get<core::EdgeRequest>(r)));
  });
  if (!s.ok()) return s;
  s = transport_->Serve(transport::Service::kImportPrior,
                        [this, prior = std::make_shared<PriorJunctionsHandler>(store_.get())](const transport::Request& r) {
                          const auto& request = std::get<core::ImportPriorRequest>(r);
                          core::ImportPriorReply reply = prior->Handle(request);
                          if (reply.status.ok()) {
                            routes_->OnPriorLayerReplaced(request.map_id);
                            localize_->OnPriorLayerReplaced(request.map_id);
                          }
                          return transport::Reply(std::move(reply));
                        });
  if (!s.ok()) return s;

  // Ingest last: samples replayed from robots' TRANSIENT_LOCAL history start flowing now.
  s = transport_->SubscribeUndecodable(
      [this](core::UndecodableSample u) { pipeline_->OnUndecodable(u); });
  if (!s.ok()) return s;
  s = transport_->SubscribeIdentityMismatch(
      [this](core::IdentityMismatch m) { pipeline_->OnIdentityMismatch(m); });
  if (!s.ok()) return s;
  s = transport_->Subscribe(Topic::kKeyframes, [this](transport::TopicMessage m) {
    pipeline_->OnKeyframe(std::get<core::Keyframe>(std::move(m)));
  });
  if (!s.ok()) return s;
  s = transport_->Subscribe(Topic::kDetections, [this](transport::TopicMessage m) {
    pipeline_->OnDetections(std::get<core::DetectionSet>(std::move(m)));
  });
  if (!s.ok()) return s;
  s = transport_->Subscribe(Topic::kScans, [this](transport::TopicMessage m) {
    pipeline_->OnScan(std::get<core::Scan>(std::move(m)));
  });
  if (!s.ok()) return s;
  s = transport_->Subscribe(Topic::kLoopClosures, [this](transport::TopicMessage m) {
    pipeline_->OnLoopClosure(std::get<core::LoopClosure>(std::move(m)));
  });
  if (!s.ok()) return s;
  s = transport_->Subscribe(Topic::kEdgeStates, [this](transport::TopicMessage m) {
    TakeEdgeStateReport(std::get<core::EdgeStateReport>(m), options_.ingest.validation, *edges_,
                        [this](const core::EdgeStateReport& r, ingest::Rejection why) {
                          pipeline_->RefuseSample(r.map_id, r.robot_id, core::SampleKind::kEdgeState, r.edge_id,
                                                  std::move(why));
                        });
  });
  if (!s.ok()) return s;
  s = transport_->Subscribe(Topic::kCategoryVectors, [this](transport::TopicMessage m) {
    pipeline_->OnCategoryVector(std::get<core::CategoryVector>(std::move(m)));
  });
  if (!s.ok()) return s;

  running_ = true;
  ticker_ = std::thread([this] { TickLoop(); });
  PG_LOG(kInfo) << "placegraphd serving database " << options_.store.path << " on DDS domain "
                << options_.transport.domain_id;
  return Status::Ok();
}

void Daemon::TickLoop() {
  while (running_) {
    pipeline_->Tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void Daemon::PublishEvent(core::MapEvent event) {
  if (routes_) routes_->OnMapEvent(event);
  if (localize_) localize_->OnMapEvent(event);
  {
    std::lock_guard<std::mutex> lock(events_mutex_);
    event.sequence_number = ++event_sequence_[event.map_id];
  }
  PublishWhileServing(event, "map event");
  // After the event that told of a traversal, the one that reopens the edge it drove.
  if (edges_) edges_->OnMapEvent(event);
}

template <typename Message>
void Daemon::PublishWhileServing(const Message& message, const char* what) {
  std::shared_lock<std::shared_mutex> lock(serving_mutex_);
  if (!serving_) return;
  if (Status s = transport_->Publish(message); !s.ok()) PG_LOG(kWarning) << what << ": " << s.ToString();
}

Status Daemon::Shutdown() {
  if (shut_down_) return Status::Ok();
  shut_down_ = true;
  Status result;
  if (pipeline_) pipeline_->StopIntake();
  running_ = false;
  if (ticker_.joinable()) ticker_.join();
  {
    // Each worker maps what it holds and stores it before the store closes.
    std::lock_guard<std::mutex> lock(workers_mutex_);
    for (auto& [map_id, worker] : workers_) worker->Stop();
  }
  if (store_) {
    // Commit callbacks still publish their acks: the transport is alive until after this.
    result = store_->Flush();
    if (Status s = store_->Close(); result.ok()) result = s;
  }
  if (pipeline_) pipeline_->Tick();
  // Give the last acks a moment on the wire before the writers go away.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  {
    // reset() nulls transport_ before the reader threads stop: a sample they deliver meanwhile
    // (refused, intake being stopped) must not publish through it.
    std::unique_lock<std::shared_mutex> lock(serving_mutex_);
    serving_ = false;
  }
  transport_.reset();
  workers_.clear();
  map_queries_.reset();
  edges_.reset();
  routes_.reset();
  localize_.reset();
  pipeline_.reset();
  store_.reset();
  PG_LOG(kInfo) << "placegraphd stopped: " << result.ToString();
  return result;
}

}  // namespace placegraph::daemon
