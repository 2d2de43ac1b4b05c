#include "service/daemon/imported_map.h"

namespace placegraph::daemon {

storage::MappingLogEntry ImportMarker(const std::string& source_map) {
  storage::MappingLogEntry marker;
  marker.kind = storage::MappingLogEntry::Kind::kFlush;
  marker.keyframe.robot_id = std::string(kImportMarkerRobot);
  marker.matched.robot_id = source_map;
  return marker;
}

Result<std::optional<std::string>> ImportedFrom(storage::MapStoreInterface& store, const std::string& map_id) {
  Result<storage::MappingLogPage> first = store.LoadMappingLog(map_id, 0, 1);
  if (!first.ok()) return first.status();
  if (first->entries.empty()) return std::optional<std::string>();
  const storage::MappingLogEntry& e = first->entries.front();
  if (e.kind != storage::MappingLogEntry::Kind::kFlush || e.keyframe.robot_id != kImportMarkerRobot) {
    return std::optional<std::string>();
  }
  return std::optional<std::string>(e.matched.robot_id);
}

}  // namespace placegraph::daemon
