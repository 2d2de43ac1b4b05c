// Everything placegraphd can be told, from its config file and then its flags (flags win).
// main() parses them; Daemon validates and uses them.
#ifndef PLACEGRAPH_SERVICE_DAEMON_DAEMON_OPTIONS_H_
#define PLACEGRAPH_SERVICE_DAEMON_DAEMON_OPTIONS_H_

#include <string>
#include <vector>

#include "service/core/log.h"
#include "service/core/status.h"
#include "service/ingest/ingest_pipeline.h"
#include "service/mapping/place_segmenter_options.h"
#include "service/transport/transport_interface.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

struct DaemonOptions {
  storage::MapStoreOptions store;            // --db FILE and batching
  transport::TransportOptions transport;     // --domain N, --loopback-only
  transport::Vendor vendor = transport::Vendor::kFastDds;  // --dds fastdds|cyclonedds
  ingest::IngestOptions ingest;              // --auto-create-maps and validation limits
  bool mapping = true;                       // --no-mapping: store keyframes, build no places
  mapping::PlaceSegmenterOptions segmenter;  // --ablate objects|covisibility|merge
  LogLevel log_level = LogLevel::kInfo;      // --log-level
  uint32_t default_tail = 20;                // keyframes listed when a query gives no limit
  uint32_t max_tail = 4096;                  // the IDL bound of a keyframe list
  bool help = false;                         // --help: print the usage and exit
  Status Validate() const;
};

// Parses `placegraphd` arguments (argv without the program name). A --config FILE is read first
// (lines `key = value`, `#` comments; keys are the flag names without dashes), then the flags.
// Errors: kInvalidArgument naming the flag, key or file.
Result<DaemonOptions> ParseDaemonArguments(const std::vector<std::string>& args);

// The usage text printed for --help and on a usage error.
std::string DaemonUsage();

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_DAEMON_OPTIONS_H_
