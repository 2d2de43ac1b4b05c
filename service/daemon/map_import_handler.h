// Answers the `import` service (`placegraph import --snapshot FILE --map NEW`): gathers a
// snapshot's chunks, checks the whole file, and stores it as a new, imported map. Daemon serves
// it from transport threads.
#ifndef PLACEGRAPH_SERVICE_DAEMON_MAP_IMPORT_HANDLER_H_
#define PLACEGRAPH_SERVICE_DAEMON_MAP_IMPORT_HANDLER_H_

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>

#include "service/core/queries.h"
#include "service/core/status.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

struct MapImportOptions {
  // A snapshot announced larger is refused at its first chunk: the handler holds a file whole
  // until its last chunk came (1 GiB: about 10 million keyframes and places).
  uint64_t max_snapshot_bytes = uint64_t{1} << 30;
  // Uploads gathered at once; one more drops the one that has waited longest for a chunk.
  size_t max_open_uploads = 2;

  // Names the broken rule: max_snapshot_bytes >= 1, max_open_uploads >= 1.
  Status Validate() const;
};

class MapImportHandler {
 public:
  // Called (on the handling thread) with each map imported, after it is committed.
  using ImportedSink = std::function<void(const std::string& map_id)>;

  // `store` outlives the handler; `options` must validate (asserted).
  MapImportHandler(storage::MapStoreInterface* store, ImportedSink on_imported, MapImportOptions options = {});

  // Takes chunk `chunk_index` of upload `upload_id` (chunks in order from 0; the last one sent
  // again is answered again); after the last, decodes and checks the file and writes it
  // (map_snapshot_writer.h). Thread-safe. Errors in the reply, each counted (refused()) and
  // changing nothing stored: kInvalidArgument for a chunk out of order, sizes that disagree, a
  // file that is no snapshot or an inconsistent one (snapshot_codec.h); kAlreadyExists when the
  // map exists; the store's.
  core::ImportReply Handle(const core::ImportRequest& request);

  uint64_t refused() const { return refused_; }

 private:
  struct Upload {
    std::string map_id;
    uint32_t chunk_count = 0;
    uint64_t total_bytes = 0;
    uint32_t received = 0;
    std::string bytes;
    uint64_t last_touch = 0;  // the handler's request count at its last chunk
  };

  core::ImportReply Refuse(Status status);
  core::ImportReply Finish(const std::string& map_id, const std::string& bytes);

  storage::MapStoreInterface* const store_;
  const ImportedSink on_imported_;
  const MapImportOptions options_;
  std::mutex mutex_;
  std::map<uint64_t, Upload> uploads_;  // by upload id
  uint64_t requests_ = 0;
  std::atomic<uint64_t> refused_{0};
};

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_MAP_IMPORT_HANDLER_H_
