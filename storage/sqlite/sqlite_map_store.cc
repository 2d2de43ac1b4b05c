#include "storage/sqlite/sqlite_map_store.h"

#include <cassert>
#include <utility>

#include "service/core/log.h"
#include "storage/sqlite/category_list_text.h"
#include "storage/sqlite/create_sqlite_map_store.h"
#include "storage/sqlite/schema_migrations.h"

namespace placegraph::storage {

Result<std::unique_ptr<MapStoreInterface>> CreateSqliteMapStore(const MapStoreOptions& options) {
  Result<std::unique_ptr<sqlite::SqliteMapStore>> store = sqlite::SqliteMapStore::Open(options);
  if (!store.ok()) return store.status();
  return std::unique_ptr<MapStoreInterface>(std::move(*store));
}

namespace sqlite {
namespace {

int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

Status ReadOnly(const std::string& path) {
  return FailedPrecondition("store '" + path + "' is open read-only");
}

}  // namespace

SqliteMapStore::SqliteMapStore(const MapStoreOptions& options, const SqliteTuning& tuning)
    : options_(options),
      tuning_(tuning),
      queue_(options.max_queue_samples, options.max_batch_samples, options.max_batch_delay) {}

Result<std::unique_ptr<SqliteMapStore>> SqliteMapStore::Open(const MapStoreOptions& options,
                                                             const SqliteTuning& tuning) {
  if (Status s = options.Validate(); !s.ok()) return s;
  assert(tuning.checkpoint_trigger_pages > 0 &&
         tuning.wal_limit_pages >= tuning.checkpoint_trigger_pages);
  std::unique_ptr<SqliteMapStore> store(new SqliteMapStore(options, tuning));
  // The write connection comes first: it creates the file, switches it to WAL and migrates
  // it, so the read connection opens a file at the latest schema.
  if (!options.read_only) {
    if (Status s = store->OpenWriter(); !s.ok()) return s;
  }
  Result<std::unique_ptr<Database>> read_db =
      Database::Open(options.path, OpenMode::kReadOnly, tuning.busy_timeout);
  if (!read_db.ok()) return read_db.status();
  if (options.read_only) {
    if (Status s = CheckSchemaIsLatest(**read_db); !s.ok()) return s;
  }
  Result<std::unique_ptr<MapReader>> reader = MapReader::Create(std::move(*read_db));
  if (!reader.ok()) return reader.status();
  store->reader_ = std::move(*reader);
  // A connection of its own, so a rebuild's long walk never holds clients' queries up.
  Result<std::unique_ptr<Database>> rebuild_db =
      Database::Open(options.path, OpenMode::kReadOnly, tuning.busy_timeout);
  if (!rebuild_db.ok()) return rebuild_db.status();
  Result<std::unique_ptr<RebuildReader>> rebuild_reader = RebuildReader::Create(std::move(*rebuild_db));
  if (!rebuild_reader.ok()) return rebuild_reader.status();
  store->rebuild_reader_ = std::move(*rebuild_reader);
  Result<std::unique_ptr<Database>> junction_db =
      Database::Open(options.path, OpenMode::kReadOnly, tuning.busy_timeout);
  if (!junction_db.ok()) return junction_db.status();
  Result<std::unique_ptr<JunctionLayerReader>> junction_reader = JunctionLayerReader::Create(std::move(*junction_db));
  if (!junction_reader.ok()) return junction_reader.status();
  store->junction_reader_ = std::move(*junction_reader);
  Result<std::unique_ptr<Database>> route_db = Database::Open(options.path, OpenMode::kReadOnly, tuning.busy_timeout);
  if (!route_db.ok()) return route_db.status();
  Result<std::unique_ptr<RouteElementReader>> route_reader = RouteElementReader::Create(std::move(*route_db));
  if (!route_reader.ok()) return route_reader.status();
  store->route_reader_ = std::move(*route_reader);
  Result<std::unique_ptr<Database>> prior_db = Database::Open(
      options.path, options.read_only ? OpenMode::kReadOnly : OpenMode::kReadWrite, tuning.busy_timeout);
  if (!prior_db.ok()) return prior_db.status();
  Result<std::unique_ptr<PriorLayerStore>> prior_store = PriorLayerStore::Create(std::move(*prior_db), options.read_only);
  if (!prior_store.ok()) return prior_store.status();
  store->prior_store_ = std::move(*prior_store);
  Result<std::unique_ptr<Database>> edge_db = Database::Open(
      options.path, options.read_only ? OpenMode::kReadOnly : OpenMode::kReadWrite, tuning.busy_timeout);
  if (!edge_db.ok()) return edge_db.status();
  Result<std::unique_ptr<EdgeStateStore>> edge_store = EdgeStateStore::Create(std::move(*edge_db), options.read_only);
  if (!edge_store.ok()) return edge_store.status();
  store->edge_state_store_ = std::move(*edge_store);
  if (!options.read_only) {
    store->writer_thread_ = std::thread([s = store.get()] { s->RunWriter(); });
    store->writer_id_ = store->writer_thread_.get_id();
  }
  return store;
}

Status SqliteMapStore::OpenWriter() {
  Result<std::unique_ptr<Database>> db =
      Database::Open(options_.path, OpenMode::kReadWrite, tuning_.busy_timeout);
  if (!db.ok()) return db.status();
  write_db_ = std::move(*db);
  write_db_->SetCommitGate(&commit_gate_);
  if (Status s = MigrateTo(*write_db_, LatestSchemaVersion()); !s.ok()) return s;
  Result<std::unique_ptr<BatchWriter>> writer = BatchWriter::Create(write_db_.get(), &skipped_);
  if (!writer.ok()) return writer.status();
  writer_ = std::move(*writer);
  Result<std::unique_ptr<WalCheckpointer>> checkpointer =
      WalCheckpointer::Start(options_.path, tuning_.checkpoint_trigger_pages, tuning_.busy_timeout);
  if (!checkpointer.ok()) return checkpointer.status();
  checkpointer_ = std::move(*checkpointer);

  db = Database::Open(options_.path, OpenMode::kReadWrite, tuning_.busy_timeout);
  if (!db.ok()) return db.status();
  create_db_ = std::move(*db);
  create_db_->SetCommitGate(&commit_gate_);
  Result<Statement> insert = create_db_->Prepare(
      "INSERT INTO maps (map_id, created_ns) VALUES (?1, ?2) ON CONFLICT (map_id) DO NOTHING");
  if (!insert.ok()) return insert.status();
  insert_map_ = std::move(*insert);
  Result<Statement> insert_categories =
      create_db_->Prepare("INSERT INTO map_categories (map_id, names, prior) VALUES (?1, ?2, ?3)");
  if (!insert_categories.ok()) return insert_categories.status();
  insert_map_categories_ = std::move(*insert_categories);
  return Status::Ok();
}

SqliteMapStore::~SqliteMapStore() {
  assert(!OnWriterThread() && "the store destroyed from its own commit callback");
  Close();
}

void SqliteMapStore::RunWriter() {
  std::vector<QueuedSample> batch;
  batch.reserve(options_.max_batch_samples);
  CommittedBatch committed;
  while (queue_.PopBatch(&batch)) {
    Status status = writer_->Apply(batch, &committed);
    if (!status.ok()) {
      PG_LOG(kError) << "storage: rolled back a batch of " << batch.size()
                     << " samples: " << status.ToString();
    } else {
      std::shared_ptr<const std::function<void(const CommittedBatch&)>> callback;
      {
        std::lock_guard<std::mutex> lock(callback_mutex_);
        callback = callback_;
      }
      if (callback && *callback) (*callback)(committed);
    }
    // After the callback, so a Flush() returns only once the acks of its samples went out.
    queue_.MarkDone(batch.back().sequence, status);
    batch.clear();
    const int wal_pages = write_db_->WalPages();
    if (wal_pages >= tuning_.wal_limit_pages) {
      checkpointer_->CheckpointAndWait();
    } else {
      checkpointer_->Nudge(wal_pages);
    }
  }
}

Status SqliteMapStore::Push(Sample sample) {
  if (options_.read_only) return ReadOnly(options_.path);
  return queue_.Push(std::move(sample));
}

Status SqliteMapStore::EnqueueKeyframe(core::Keyframe keyframe) {
  return Push(std::move(keyframe));
}

Status SqliteMapStore::EnqueueDetections(core::DetectionSet detections) {
  return Push(std::move(detections));
}

Status SqliteMapStore::EnqueueScan(core::Scan scan) { return Push(std::move(scan)); }

Status SqliteMapStore::EnqueueLoopClosure(core::LoopClosure loop_closure) {
  return Push(std::move(loop_closure));
}

Status SqliteMapStore::EnqueueCategoryVector(core::CategoryVector vector) { return Push(std::move(vector)); }

Status SqliteMapStore::EnqueuePlaceGraphUpdate(PlaceGraphUpdate update) {
  return Push(std::move(update));
}

void SqliteMapStore::SetCommitCallback(std::function<void(const CommittedBatch&)> callback) {
  auto shared =
      std::make_shared<const std::function<void(const CommittedBatch&)>>(std::move(callback));
  std::lock_guard<std::mutex> lock(callback_mutex_);
  callback_ = std::move(shared);
}

Status SqliteMapStore::Flush() {
  if (OnWriterThread()) {
    return FailedPrecondition("Flush() called from the commit callback would wait for itself");
  }
  return queue_.WaitForPushed();
}

Status SqliteMapStore::ReadConsistently(const std::function<Status()>& reads) {
  std::shared_lock<std::shared_mutex> hold = commit_gate_.HoldForReads();
  return reads();
}

Status SqliteMapStore::CreateMap(const std::string& map_id, const core::MapCategories& categories) {
  if (options_.read_only) return ReadOnly(options_.path);
  if (map_id.empty()) return InvalidArgument("map id is empty");
  std::lock_guard<std::mutex> lock(create_mutex_);
  if (!create_db_) return Unavailable("store is closed");
  // The map and its categories in one short transaction: committed (or failed) on return.
  if (Status s = create_db_->BeginImmediate(); !s.ok()) return s;
  Status s = insert_map_.BindText(1, map_id).BindInt64(2, NowNs()).Run();
  const bool created = s.ok() && create_db_->Changes() > 0;
  if (created && !categories.names.empty()) {
    s = insert_map_categories_.BindText(1, map_id)
            .BindText(2, JoinCategoryNames(categories.names))
            .BindText(3, JoinCategoryPrior(categories.prior))
            .Run();
  }
  if (s.ok() && created) s = create_db_->Commit();
  if (!s.ok() || !created) {
    create_db_->Rollback();
    if (!s.ok()) return s;
    return Status(ErrorCode::kAlreadyExists, "map '" + map_id + "' already exists");
  }
  return Status::Ok();
}

Result<core::MapCategories> SqliteMapStore::LoadMapCategories(const std::string& map_id) {
  return reader_->LoadMapCategories(map_id);
}

Result<std::vector<core::MapInfo>> SqliteMapStore::ListMaps() { return reader_->ListMaps(); }

Result<std::vector<RobotProgress>> SqliteMapStore::ListRobotProgress() {
  return reader_->ListRobotProgress();
}

Result<std::vector<core::KeyframeInfo>> SqliteMapStore::TailKeyframes(const std::string& map_id,
                                                                     const std::string& robot_id, uint32_t limit,
                                                                     uint64_t before_id) {
  return reader_->TailKeyframes(map_id, robot_id, limit, before_id);
}

Result<bool> SqliteMapStore::HasKeyframe(const std::string& map_id, const std::string& robot_id,
                                         uint64_t keyframe_id) {
  return reader_->HasKeyframe(map_id, robot_id, keyframe_id);
}

Result<std::vector<core::Keyframe>> SqliteMapStore::LoadKeyframes(const std::string& map_id) {
  return reader_->LoadKeyframes(map_id);
}

Result<std::vector<core::PlaceInfo>> SqliteMapStore::ListPlaces(const std::string& map_id, uint64_t after_id,
                                                                uint32_t limit) {
  return reader_->ListPlaces(map_id, after_id, limit);
}

Result<core::Scan> SqliteMapStore::LoadScan(const std::string& map_id, const std::string& robot_id,
                                            uint64_t scan_id) {
  return rebuild_reader_->LoadScan(map_id, robot_id, scan_id);
}

Result<core::Keyframe> SqliteMapStore::LoadKeyframe(const std::string& map_id, const core::KeyframeRef& keyframe,
                                                    bool with_descriptors) {
  return rebuild_reader_->LoadKeyframe(map_id, keyframe, with_descriptors);
}

Result<core::DetectionSet> SqliteMapStore::LoadDetections(const std::string& map_id,
                                                          const core::KeyframeRef& keyframe) {
  return rebuild_reader_->LoadDetections(map_id, keyframe);
}

Result<core::LoopClosure> SqliteMapStore::LoadLoopClosure(const std::string& map_id, const core::KeyframeRef& current,
                                                          const core::KeyframeRef& matched) {
  return rebuild_reader_->LoadLoopClosure(map_id, current, matched);
}

Result<core::CategoryVector> SqliteMapStore::LoadCategoryVector(const std::string& map_id,
                                                                const core::KeyframeRef& keyframe) {
  return rebuild_reader_->LoadCategoryVector(map_id, keyframe);
}

Result<MappingLogPage> SqliteMapStore::LoadMappingLog(const std::string& map_id, uint64_t after_entry,
                                                      uint32_t limit) {
  return rebuild_reader_->LoadMappingLog(map_id, after_entry, limit);
}

Result<UnloggedInputsPage> SqliteMapStore::ListUnloggedInputs(const std::string& map_id, UnloggedCursor after,
                                                              uint32_t limit) {
  return rebuild_reader_->ListUnloggedInputs(map_id, after, limit);
}

Result<std::vector<StoredPlace>> SqliteMapStore::ListStoredPlaces(const std::string& map_id) {
  return rebuild_reader_->ListStoredPlaces(map_id);
}

Result<StoredJunctionLayer> SqliteMapStore::ListJunctionLayer(const std::string& map_id) {
  return junction_reader_->ListJunctionLayer(map_id);
}

Result<std::optional<StoredEdge>> SqliteMapStore::LoadEdge(const std::string& map_id, uint64_t edge_id) {
  return route_reader_->LoadEdge(map_id, edge_id);
}

Result<std::optional<core::JunctionInfo>> SqliteMapStore::LoadJunction(const std::string& map_id, uint64_t junction_id) {
  return route_reader_->LoadJunction(map_id, junction_id);
}
Status SqliteMapStore::ReplacePriorLayer(const std::string& map_id, const PriorLayer& layer) {
  if (options_.read_only) return ReadOnly(options_.path);
  return prior_store_->Replace(map_id, layer);
}

Result<PriorLayer> SqliteMapStore::LoadPriorLayer(const std::string& map_id) { return prior_store_->Load(map_id); }

Status SqliteMapStore::SetEdgeState(const std::string& map_id, const core::EdgeState& state) {
  return edge_state_store_->SetState(map_id, state);
}
Result<std::vector<core::EdgeState>> SqliteMapStore::ListEdgeStates(const std::string& map_id) {
  return edge_state_store_->ListStates(map_id);
}
Status SqliteMapStore::SetEdgeRestriction(const std::string& map_id, const core::EdgeRestriction& restriction) {
  return edge_state_store_->SetRestriction(map_id, restriction);
}
Status SqliteMapStore::RemoveEdgeRestriction(const std::string& map_id, const std::string& robot_id, uint64_t edge_id) {
  return edge_state_store_->RemoveRestriction(map_id, robot_id, edge_id);
}
Result<std::vector<core::EdgeRestriction>> SqliteMapStore::ListEdgeRestrictions(const std::string& map_id) {
  return edge_state_store_->ListRestrictions(map_id);
}
Status SqliteMapStore::AddEdgeTraversalTime(const std::string& map_id, uint64_t edge_id, double seconds) {
  return edge_state_store_->AddTraversalTime(map_id, edge_id, seconds);
}
Status SqliteMapStore::SetEdgeTraversalTimes(const std::string& map_id, const core::TraversalTimes& times) {
  return edge_state_store_->SetTraversalTimes(map_id, times);
}
Result<std::vector<core::TraversalTimes>> SqliteMapStore::ListEdgeTraversalTimes(const std::string& map_id) {
  return edge_state_store_->ListTraversalTimes(map_id);
}

Result<std::vector<core::PlaceEdge>> SqliteMapStore::ListPlaceEdges(const std::string& map_id) {
  return rebuild_reader_->ListPlaceEdges(map_id);
}

Result<std::vector<KeyframePlace>> SqliteMapStore::ListKeyframePlaces(const std::string& map_id, int64_t after_row,
                                                                      uint32_t limit) {
  return rebuild_reader_->ListKeyframePlaces(map_id, after_row, limit);
}

Status SqliteMapStore::Close() {
  if (OnWriterThread()) {
    return FailedPrecondition("Close() called from the commit callback would wait for itself");
  }
  std::lock_guard<std::mutex> lock(close_mutex_);
  if (closed_) return close_status_;
  closed_ = true;
  queue_.Close();
  if (writer_thread_.joinable()) writer_thread_.join();
  checkpointer_.reset();
  close_status_ = queue_.WaitForPushed();  // a failure no Flush() reported yet
  if (reader_) reader_->Close();
  if (rebuild_reader_) rebuild_reader_->Close();
  if (junction_reader_) junction_reader_->Close();
  if (route_reader_) route_reader_->Close();
  if (prior_store_) prior_store_->Close();
  if (edge_state_store_) edge_state_store_->Close();
  {
    std::lock_guard<std::mutex> create_lock(create_mutex_);
    insert_map_ = Statement();
    insert_map_categories_ = Statement();
    create_db_.reset();
  }
  writer_.reset();
  write_db_.reset();  // closing last, it checkpoints the WAL into the file and removes it
  return close_status_;
}

}  // namespace sqlite
}  // namespace placegraph::storage
