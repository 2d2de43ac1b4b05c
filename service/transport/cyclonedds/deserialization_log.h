// Cyclone DDS tells of a received sample it could not decode (a string over its bound or without
// its NUL, an enum outside its list, malformed CDR) only in its log: "data(application, vendor
// 1.16): <writer GUID> #<seq>: deserialization <topic>/<type> failed (<why>)", then drops it.
// This log sink reads those lines and hands each to the participants watching that domain; every
// line still goes to stderr, as Cyclone's own sink does. The Participant registers itself.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_DESERIALIZATION_LOG_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_DESERIALIZATION_LOG_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "service/transport/participant_interface.h"

namespace placegraph::transport::cyclonedds {

struct DeserializationFailure {
  std::string writer;      // 32 hex digits
  std::string topic_name;  // as the writer named it
  std::string why;
};

// The failure a Cyclone log line reports, nullopt for any other line.
std::optional<DeserializationFailure> ParseDeserializationFailure(std::string_view line);

// Reports the failures logged for `domain_id` to `callback` until the returned id is passed to
// StopWatching. Installs the log sink on first use. Thread-safe.
uint64_t WatchDeserializationFailures(uint32_t domain_id, UndecodableCallback callback);
void StopWatching(uint64_t watch_id);

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_DESERIALIZATION_LOG_H_
