#include "service/daemon/map_import_handler.h"

#include <algorithm>
#include <cassert>

#include "service/core/log.h"
#include "service/daemon/map_snapshot_writer.h"
#include "service/snapshot/snapshot_codec.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::daemon {

Status MapImportOptions::Validate() const {
  if (max_snapshot_bytes < 1) return InvalidArgument("MapImportOptions.max_snapshot_bytes must be >= 1");
  if (max_open_uploads < 1) return InvalidArgument("MapImportOptions.max_open_uploads must be >= 1");
  return Status::Ok();
}

MapImportHandler::MapImportHandler(storage::MapStoreInterface* store, ImportedSink on_imported,
                                   MapImportOptions options)
    : store_(store), on_imported_(std::move(on_imported)), options_(options) {
  assert(options_.Validate().ok());
}

core::ImportReply MapImportHandler::Refuse(Status status) {
  ++refused_;
  PG_LOG(kWarning) << "import refused: " << status.ToString();
  core::ImportReply reply;
  reply.status = std::move(status);
  return reply;
}

core::ImportReply MapImportHandler::Handle(const core::ImportRequest& r) {
  constexpr uint64_t kChunk = transport::idl::kMaxSnapshotChunkBytes;
  std::string whole;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++requests_;
    auto it = uploads_.find(r.upload_id);
    if (r.chunk_index == 0 && it == uploads_.end()) {
      if (r.map_id.empty()) return Refuse(InvalidArgument("import: the new map's id is empty"));
      if (r.total_bytes > options_.max_snapshot_bytes) {
        return Refuse(InvalidArgument("import: a snapshot of " + std::to_string(r.total_bytes) +
                                      " bytes is larger than the " + std::to_string(options_.max_snapshot_bytes) +
                                      " this daemon takes"));
      }
      const uint64_t chunks = std::max<uint64_t>(1, (r.total_bytes + kChunk - 1) / kChunk);
      if (r.chunk_count != chunks) {
        return Refuse(InvalidArgument("import: " + std::to_string(r.total_bytes) + " bytes make " +
                                      std::to_string(chunks) + " chunks, not " + std::to_string(r.chunk_count)));
      }
      if (uploads_.size() >= options_.max_open_uploads) {
        auto oldest = std::min_element(uploads_.begin(), uploads_.end(), [](const auto& a, const auto& b) {
          return a.second.last_touch < b.second.last_touch;
        });
        PG_LOG(kWarning) << "import: dropping the upload of map '" << oldest->second.map_id << "' (waited longest)";
        uploads_.erase(oldest);
      }
      it = uploads_.emplace(r.upload_id, Upload{r.map_id, r.chunk_count, r.total_bytes, 0, {}, 0}).first;
      it->second.bytes.reserve(r.total_bytes);
    }
    if (it == uploads_.end()) {
      return Refuse(InvalidArgument("import: chunk " + std::to_string(r.chunk_index) + " of an upload not begun (or dropped)"));
    }
    Upload& u = it->second;
    u.last_touch = requests_;
    core::ImportReply reply;
    if (r.chunk_index + 1 == u.received) {  // a repeat of the last chunk (its reply was lost)
      reply.chunks_received = u.received;
      return reply;
    }
    const uint64_t expected_size = std::min(kChunk, u.total_bytes - std::min(u.total_bytes, uint64_t{u.received} * kChunk));
    if (r.map_id != u.map_id || r.chunk_index != u.received || r.chunk_count != u.chunk_count ||
        r.total_bytes != u.total_bytes || r.chunk.size() != expected_size) {
      const std::string map_id = u.map_id;
      const uint32_t received = u.received;
      uploads_.erase(it);
      return Refuse(InvalidArgument("import of map '" + map_id + "': expected chunk " + std::to_string(received) +
                                    " of " + std::to_string(expected_size) + " bytes, got chunk " +
                                    std::to_string(r.chunk_index) + " of " + std::to_string(r.chunk.size()) +
                                    " (the upload is dropped)"));
    }
    u.bytes.append(r.chunk.begin(), r.chunk.end());
    ++u.received;
    if (u.received < u.chunk_count) {
      reply.chunks_received = u.received;
      return reply;
    }
    whole = std::move(u.bytes);
    uploads_.erase(it);
  }
  return Finish(r.map_id, whole);
}

core::ImportReply MapImportHandler::Finish(const std::string& map_id, const std::string& bytes) {
  Result<snapshot::MapSnapshot> decoded = snapshot::DecodeSnapshot(bytes);
  if (!decoded.ok()) return Refuse(Status(decoded.status().code(), "import: " + decoded.status().message()));
  if (Status s = WriteImportedMap(*store_, map_id, *decoded); !s.ok()) return Refuse(s);
  PG_LOG(kInfo) << "imported map '" << map_id << "' from a snapshot of '" << decoded->map_id << "': "
                << decoded->places.size() << " places, " << decoded->junctions.size() << " junctions, "
                << decoded->keyframes.size() << " keyframes";
  if (on_imported_) on_imported_(map_id);
  core::ImportReply reply;
  reply.chunks_received = static_cast<uint32_t>(std::max<size_t>(1, (bytes.size() + transport::idl::kMaxSnapshotChunkBytes - 1) /
                                                                         transport::idl::kMaxSnapshotChunkBytes));
  reply.imported = true;
  reply.places = static_cast<uint32_t>(decoded->places.size());
  reply.junctions = static_cast<uint32_t>(decoded->junctions.size());
  reply.keyframes = decoded->keyframes.size();
  return reply;
}

}  // namespace placegraph::daemon
