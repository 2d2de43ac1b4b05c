#include "bench/restart/stored_map.h"

#include <atomic>
#include <chrono>
#include <memory>

#include "service/ingest/ingest_pipeline.h"
#include "service/ingest/mapping_worker.h"
#include "service/mapping/place_segmenter_factory.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/create_sqlite_map_store.h"

namespace placegraph::bench {

Status StoredMapOptions::Validate() const {
  if (keyframes == 0) return InvalidArgument("keyframes must be > 0");
  if (settle_every == 0) return InvalidArgument("settle_every must be > 0");
  if (scan.room_size_m != floor.room_size_m) return InvalidArgument("the scan's room size must be the floor's");
  return Status::Ok();
}

Result<StoredMapFigures> BuildStoredMap(const std::string& path, const StoredMapOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  storage::MapStoreOptions store_options;
  store_options.path = path;
  auto opened = storage::CreateSqliteMapStore(store_options);
  if (!opened.ok()) return opened.status();
  std::unique_ptr<storage::MapStoreInterface> store = std::move(opened).value();
  const std::string& map_id = options.floor.map_id;
  ingest::MappingWorker worker(map_id, mapping::CreatePlaceSegmenter(mapping::PlaceSegmenterOptions{}), store.get(),
                               [](core::MapEvent) {});
  std::atomic<uint64_t> refused{0};
  ingest::IngestPipeline pipeline(
      ingest::IngestOptions{}, store.get(), [&refused](const core::Reject&) { ++refused; }, [](const core::Ack&) {},
      [start] { return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count(); },
      [&worker](const std::string&, ingest::MappingSample sample) { worker.Submit(std::move(sample)); });
  store->SetCommitCallback([&pipeline](const storage::CommittedBatch& b) { pipeline.OnCommitted(b); });
  if (Status s = pipeline.Start(); !s.ok()) return s;
  if (Status s = pipeline.CreateMap(map_id); !s.ok()) return s;
  worker.Start();
  SyntheticFloor floor(options.floor);
  const auto settle = [&]() -> Status {
    if (Status s = store->Flush(); !s.ok()) return s;
    worker.WaitIdle();
    return refused == 0 ? Status::Ok() : Internal(std::to_string(refused) + " samples refused by ingest");
  };
  const auto feed = [&]() -> Status {
    while (floor.produced() < options.keyframes) {
      core::Keyframe keyframe = floor.Next();
      core::Scan scan = RoomScanAt(keyframe, options.scan);
      pipeline.OnKeyframe(std::move(keyframe));
      pipeline.OnScan(std::move(scan));
      if (floor.produced() % options.settle_every == 0) {
        if (Status s = settle(); !s.ok()) return s;
      }
    }
    return settle();
  };
  const Status fed = feed();
  // Stopped and closed whatever happened: the store's writer calls into the pipeline.
  worker.Stop();
  pipeline.StopIntake();
  const Status closed = store->Close();
  if (!fed.ok()) return fed;
  if (!closed.ok()) return closed;
  return StoredMapFigures{floor.produced(), std::chrono::duration<double>(Clock::now() - start).count()};
}

}  // namespace placegraph::bench
