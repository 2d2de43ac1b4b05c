// The daemon's own resident memory, for the status query.
#ifndef PLACEGRAPH_SERVICE_DAEMON_RESIDENT_MEMORY_H_
#define PLACEGRAPH_SERVICE_DAEMON_RESIDENT_MEMORY_H_

#include <cstdint>

namespace placegraph::daemon {

// This process's resident set in bytes (/proc/self/statm), 0 where it cannot be read.
uint64_t ResidentBytes();

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_RESIDENT_MEMORY_H_
