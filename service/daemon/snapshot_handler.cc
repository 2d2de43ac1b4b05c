#include "service/daemon/snapshot_handler.h"

#include <algorithm>

#include "service/daemon/map_snapshot_reader.h"
#include "service/snapshot/snapshot_codec.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::daemon {
namespace {

constexpr size_t kChunk = transport::idl::kMaxSnapshotChunkBytes;

}  // namespace

core::SnapshotReply SnapshotHandler::Handle(const core::SnapshotRequest& request) {
  core::SnapshotReply reply;
  Kept snapshot;
  if (request.snapshot_id == 0) {
    Result<snapshot::MapSnapshot> read = ReadMapSnapshot(*store_, request.map_id);
    if (!read.ok()) {
      reply.status = read.status();
      return reply;
    }
    snapshot.map_id = request.map_id;
    snapshot.bytes = std::make_shared<const std::string>(snapshot::EncodeSnapshot(std::move(read).value()));
    std::lock_guard<std::mutex> lock(mutex_);
    snapshot.id = next_id_++;
    kept_.push_back(snapshot);
    if (kept_.size() > kKeptSnapshots) kept_.pop_front();
  } else {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = std::find_if(kept_.begin(), kept_.end(), [&](const Kept& k) { return k.id == request.snapshot_id; });
    if (it == kept_.end()) {
      reply.status = NotFound("snapshot " + std::to_string(request.snapshot_id) +
                              " is no longer kept (newer exports replaced it); export again");
      return reply;
    }
    snapshot = *it;
  }
  if (snapshot.map_id != request.map_id) {
    reply.status = InvalidArgument("snapshot " + std::to_string(snapshot.id) + " is of map '" + snapshot.map_id +
                                   "', not '" + request.map_id + "'");
    return reply;
  }
  const size_t size = snapshot.bytes->size();
  const uint32_t chunks = static_cast<uint32_t>(std::max<size_t>(1, (size + kChunk - 1) / kChunk));
  if (request.chunk_index >= chunks) {
    reply.status = InvalidArgument("chunk " + std::to_string(request.chunk_index) + " of a snapshot of " +
                                   std::to_string(chunks) + " chunks");
    return reply;
  }
  reply.snapshot_id = snapshot.id;
  reply.total_bytes = size;
  reply.chunk_count = chunks;
  reply.chunk_index = request.chunk_index;
  const size_t begin = std::min(size, size_t{request.chunk_index} * kChunk);
  const size_t end = std::min(size, begin + kChunk);
  reply.chunk.assign(snapshot.bytes->begin() + static_cast<std::ptrdiff_t>(begin),
                     snapshot.bytes->begin() + static_cast<std::ptrdiff_t>(end));
  return reply;
}

}  // namespace placegraph::daemon
