#include "service/transport/writer_directory.h"

namespace placegraph::transport {
namespace {

bool Nameable(const std::string& id) {
  return !id.empty() && id.size() <= 64 && id.find('\0') == std::string::npos;
}

}  // namespace

void WriterDirectory::Record(const std::string& writer, const std::string& map_id,
                             const std::string& robot_id) {
  if (writer.empty() || !Nameable(map_id) || !Nameable(robot_id)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = writers_.find(writer);
  if (it == writers_.end()) {
    if (writers_.size() >= kMaxWriters) {
      // Scans every writer, but only when a new one arrives at the bound.
      auto oldest = writers_.begin();
      for (auto w = writers_.begin(); w != writers_.end(); ++w) {
        if (w->second.heard < oldest->second.heard) oldest = w;
      }
      writers_.erase(oldest);
    }
    it = writers_.emplace(writer, Entry{}).first;
  }
  it->second = {map_id, robot_id, ++records_};
}

std::pair<std::string, std::string> WriterDirectory::Find(const std::string& writer) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = writers_.find(writer);
  if (it == writers_.end()) return {};
  return {it->second.map_id, it->second.robot_id};
}

}  // namespace placegraph::transport
