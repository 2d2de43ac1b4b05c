#include "storage/map_store_interface.h"

#include <string>

namespace placegraph::storage {

Status MapStoreOptions::Validate() const {
  if (path.empty()) return InvalidArgument("MapStoreOptions.path must name a file");
  if (max_batch_samples == 0) {
    return InvalidArgument("MapStoreOptions.max_batch_samples must be at least 1");
  }
  if (max_batch_delay.count() < 0) {
    return InvalidArgument("MapStoreOptions.max_batch_delay must not be negative");
  }
  if (max_queue_samples < max_batch_samples) {
    return InvalidArgument(
        "MapStoreOptions.max_queue_samples (" + std::to_string(max_queue_samples) +
        ") must be at least max_batch_samples (" + std::to_string(max_batch_samples) + ")");
  }
  return Status::Ok();
}

}  // namespace placegraph::storage
