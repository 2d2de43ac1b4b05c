// Which robot each DDS writer speaks for: the (map, robot) ids of the last decodable sample it
// sent on an ingest topic. DdsTransport records every such sample and looks a writer up when one
// of its samples cannot be decoded, so the reject can name the robot. Thread-safe, bounded.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_WRITER_DIRECTORY_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_WRITER_DIRECTORY_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>

namespace placegraph::transport {

class WriterDirectory {
 public:
  // Writers remembered; a new one beyond this replaces the one heard from least recently (a
  // fleet has a few writers per robot, and a forgotten writer only loses its robot's name).
  static constexpr size_t kMaxWriters = 4096;

  // Remembers that `writer` (a GUID) sent a sample of (map_id, robot_id). Ids that could not
  // travel in a reject (over 64 bytes or holding a NUL) are not a name: the writer stays unknown.
  void Record(const std::string& writer, const std::string& map_id, const std::string& robot_id);

  // (map, robot) the writer announced; both empty when unknown.
  std::pair<std::string, std::string> Find(const std::string& writer) const;

 private:
  struct Entry {
    std::string map_id;
    std::string robot_id;
    uint64_t heard = 0;  // Record() count when last heard from
  };
  mutable std::mutex mutex_;
  std::map<std::string, Entry> writers_;
  uint64_t records_ = 0;
};

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_WRITER_DIRECTORY_H_
