#include "client/snapshot_transfer.h"

#include <algorithm>
#include <random>

#include "service/transport/wire_bounds.h"

namespace placegraph {

Result<std::string> FetchMapSnapshot(Client& client, const std::string& map_id) {
  Result<core::SnapshotReply> first = client.GetSnapshotChunk({map_id, 0, 0});
  if (!first.ok()) return first.status();
  std::string bytes;
  bytes.reserve(first->total_bytes);
  bytes.append(first->chunk.begin(), first->chunk.end());
  for (uint32_t i = 1; i < first->chunk_count; ++i) {
    Result<core::SnapshotReply> next = client.GetSnapshotChunk({map_id, first->snapshot_id, i});
    if (!next.ok()) return next.status();
    if (next->snapshot_id != first->snapshot_id || next->chunk_index != i) {
      return Internal("snapshot chunk " + std::to_string(i) + " came back as another chunk");
    }
    bytes.append(next->chunk.begin(), next->chunk.end());
  }
  if (bytes.size() != first->total_bytes) {
    return Internal("snapshot of " + std::to_string(first->total_bytes) + " bytes arrived as " +
                    std::to_string(bytes.size()));
  }
  return bytes;
}

Result<core::ImportReply> SendMapSnapshot(Client& client, const std::string& map_id, std::string_view bytes) {
  constexpr size_t kChunk = transport::idl::kMaxSnapshotChunkBytes;
  core::ImportRequest request;
  request.map_id = map_id;
  // Tells this upload from another client's (or an earlier, abandoned one of this client's).
  std::random_device random;
  request.upload_id = (uint64_t{random()} << 32 | random()) | 1;  // never 0
  request.total_bytes = bytes.size();
  request.chunk_count = static_cast<uint32_t>(std::max<size_t>(1, (bytes.size() + kChunk - 1) / kChunk));
  Result<core::ImportReply> reply = Status(ErrorCode::kInternal, "no chunk sent");
  for (uint32_t i = 0; i < request.chunk_count; ++i) {
    const std::string_view part = bytes.substr(std::min(bytes.size(), size_t{i} * kChunk), kChunk);
    request.chunk_index = i;
    request.chunk.assign(part.begin(), part.end());
    reply = client.SendImportChunk(request);
    if (!reply.ok()) return reply.status();
  }
  return reply;
}

}  // namespace placegraph
