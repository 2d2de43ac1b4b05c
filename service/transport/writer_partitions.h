// The DDS partitions each remote writer announced in discovery, by writer GUID. With DDS
// Security a robot's permissions allow it one partition, its certificate's CN, so a writer's
// partition says which robot it authenticated as. Each vendor adapter records what discovery
// tells it; DdsTransport looks a sample's writer up. Thread-safe, bounded.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_WRITER_PARTITIONS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_WRITER_PARTITIONS_H_

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace placegraph::transport {

class WriterPartitions {
 public:
  // Writers remembered; beyond this all are forgotten and re-learned (a fleet has a few per robot).
  static constexpr size_t kMaxWriters = 4096;

  // Remembers the partitions of `writer` (32 hex digits), replacing what was known.
  void Record(const std::string& writer, std::vector<std::string> partitions);
  void Forget(const std::string& writer);

  // The partitions of `writer`, waiting at most `max_wait` for discovery to tell them (a vendor
  // may deliver a sample before its discovery callback ran); nullopt when still unknown.
  std::optional<std::vector<std::string>> Find(const std::string& writer,
                                               std::chrono::milliseconds max_wait) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable recorded_;
  std::map<std::string, std::vector<std::string>> writers_;
};

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_WRITER_PARTITIONS_H_
