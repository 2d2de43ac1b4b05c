#include "service/transport/writer_partitions.h"

#include <utility>

namespace placegraph::transport {

void WriterPartitions::Record(const std::string& writer, std::vector<std::string> partitions) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (writers_.size() >= kMaxWriters && writers_.count(writer) == 0) writers_.clear();
    writers_[writer] = std::move(partitions);
  }
  recorded_.notify_all();
}

void WriterPartitions::Forget(const std::string& writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  writers_.erase(writer);
}

std::optional<std::vector<std::string>> WriterPartitions::Find(
    const std::string& writer, std::chrono::milliseconds max_wait) const {
  std::unique_lock<std::mutex> lock(mutex_);
  auto known = [&] { return writers_.count(writer) != 0; };
  if (!recorded_.wait_for(lock, max_wait, known)) return std::nullopt;
  return writers_.at(writer);
}

}  // namespace placegraph::transport
