// Cyclone DDS tells of a received sample it could not decode (a string over its bound or without
// its NUL, an enum outside its list, malformed CDR) only in its log: "data(application, vendor
// 1.16): <writer GUID> #<seq>: deserialization <topic>/<type> failed (<why>)", then drops it.
// This log sink reads those lines and hands each to every participant of the process that watches
// (Cyclone 0.10 stamps them with domain 0 whatever the domain, so they cannot be told apart by
// domain; a daemon has one participant, and a writer of another domain names no robot here).
// Every line still goes to stderr, as with Cyclone's own sink. The Participant registers itself.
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

// Reports every failure Cyclone logs to `callback` until the returned id is passed to
// StopWatching. Installs the log sink on first use. Thread-safe.
uint64_t WatchDeserializationFailures(UndecodableCallback callback);
void StopWatching(uint64_t watch_id);

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_DESERIALIZATION_LOG_H_
