// Answers the `snapshot` service (`placegraph export`): encodes a map's snapshot once and hands
// it out a chunk at a time, so the chunks of one export are of one map state. Daemon serves it
// from transport threads.
#ifndef PLACEGRAPH_SERVICE_DAEMON_SNAPSHOT_HANDLER_H_
#define PLACEGRAPH_SERVICE_DAEMON_SNAPSHOT_HANDLER_H_

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>

#include "service/core/queries.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

class SnapshotHandler {
 public:
  // Encoded snapshots kept for their chunks to be fetched: the newest ones; an export whose
  // snapshot went gets kNotFound and starts again. Bounds memory at this many snapshots.
  static constexpr size_t kKeptSnapshots = 2;

  // `store` outlives the handler.
  explicit SnapshotHandler(storage::MapStoreInterface* store) : store_(store) {}

  // snapshot_id 0: reads and encodes the map (service/snapshot/), keeps it and replies with its
  // chunk 0; else the chunk asked of a kept snapshot. Thread-safe. Errors in the reply:
  // kNotFound for an unknown map or a snapshot no longer kept, kInvalidArgument for a chunk
  // index beyond the snapshot's or a snapshot of another map, the store's.
  core::SnapshotReply Handle(const core::SnapshotRequest& request);

 private:
  struct Kept {
    uint64_t id = 0;
    std::string map_id;
    std::shared_ptr<const std::string> bytes;
  };

  storage::MapStoreInterface* const store_;
  std::mutex mutex_;
  std::deque<Kept> kept_;  // oldest first
  uint64_t next_id_ = 1;
};

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_SNAPSHOT_HANDLER_H_
