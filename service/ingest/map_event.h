// A map event as the mapping worker and the junction mapper publish it (the daemon numbers it).
// One place to fill the fields, so both layers' events read alike.
#ifndef PLACEGRAPH_SERVICE_INGEST_MAP_EVENT_H_
#define PLACEGRAPH_SERVICE_INGEST_MAP_EVENT_H_

#include <cstdint>
#include <string>
#include <utility>

#include "service/core/service_messages.h"

namespace placegraph::ingest {

inline core::MapEvent EventFor(const std::string& map_id, core::EntityKind entity, uint64_t id, core::EventKind kind,
                               uint64_t merged_into, std::string detail) {
  core::MapEvent e;
  e.map_id = map_id;
  e.entity = entity;
  e.entity_id = id;
  e.kind = kind;
  e.merged_into_id = merged_into;
  e.detail = std::move(detail);
  return e;
}

}  // namespace placegraph::ingest

#endif  // PLACEGRAPH_SERVICE_INGEST_MAP_EVENT_H_
