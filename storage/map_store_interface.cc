#include "storage/map_store_interface.h"

#include <string>

namespace placegraph::storage {

Status MapStoreOptions::Validate() const {
  if (path.empty()) return InvalidArgument("path must name a file");
  if (max_batch_samples == 0) return InvalidArgument("max_batch_samples must be at least 1");
  // 0 is allowed: the writer then commits what is queued as soon as it can, without waiting.
  if (max_batch_delay < std::chrono::milliseconds(0) || max_batch_delay > kMaxBatchDelay) {
    return InvalidArgument("max_batch_delay must be between 0 and " + std::to_string(kMaxBatchDelay.count()) +
                           " ms, got " + std::to_string(max_batch_delay.count()));
  }
  if (max_queue_samples < max_batch_samples) {
    return InvalidArgument("max_queue_samples (" + std::to_string(max_queue_samples) +
                           ") must be at least max_batch_samples (" + std::to_string(max_batch_samples) + ")");
  }
  return Status::Ok();
}

Result<std::vector<MappingLogEntry>> MapStoreInterface::LoadMappingLog(const std::string& map_id) {
  constexpr uint32_t kPage = 4096;
  std::vector<MappingLogEntry> log;
  uint64_t after = 0;
  while (true) {
    Result<MappingLogPage> page = LoadMappingLog(map_id, after, kPage);
    if (!page.ok()) return page.status();
    if (page->entries.empty()) return log;
    log.insert(log.end(), page->entries.begin(), page->entries.end());
    after = page->last_entry;
  }
}

}  // namespace placegraph::storage
