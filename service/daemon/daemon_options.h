// Everything placegraphd can be told, from its config file and then its flags (flags win).
// main() parses them; Daemon validates and uses them; --print-config prints them.
#ifndef PLACEGRAPH_SERVICE_DAEMON_DAEMON_OPTIONS_H_
#define PLACEGRAPH_SERVICE_DAEMON_DAEMON_OPTIONS_H_

#include <string>
#include <vector>

#include "service/core/log.h"
#include "service/core/status.h"
#include "service/ingest/ingest_pipeline.h"
#include "service/mapping/junction_layer/junction_layer_options.h"
#include "service/mapping/localization/path_localizer_options.h"
#include "service/mapping/place_segmenter_options.h"
#include "service/options/config_file.h"
#include "service/options/option_table.h"
#include "service/transport/transport_interface.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

// Each member's default is the option's only default: the flags, --print-config and the tests of
// deploy/placegraphd.conf and README read it from a default-constructed DaemonOptions.
struct DaemonOptions {
  storage::MapStoreOptions store;            // db, max-batch-samples, max-batch-delay-ms
  // domain, loopback-only; announced every 50 ms, so a new CLI matches it quickly (measured: the
  // wait for the daemon's announcement fell from 120-280 ms to 64-108 ms under load).
  transport::TransportOptions transport{.participant_name = "placegraphd",
                                        .announcement_period = std::chrono::milliseconds(50)};
  transport::Vendor vendor = transport::Vendor::kFastDds;  // dds
  // security: a DDS Security identity directory (README "DDS Security"), loaded into
  // transport.security; empty: no DDS Security.
  std::string security_dir;
  ingest::IngestOptions ingest;              // auto-create-maps, class-count
  bool mapping = true;                       // no-mapping: store keyframes, build no places
  mapping::PlaceSegmenterOptions segmenter;  // ablate, and every segmenter.* key
  // junction-model: the laser junction classifier's model file; "shipped" is the model the
  // repository ships (data/junction_model.yml.gz, installed to share/placegraph/), "none" runs no
  // junction layer (ResolveJunctionModel says where "shipped" is looked for).
  std::string junction_model = "shipped";
  mapping::junction_layer::JunctionLayerOptions junctions;  // every junctions.* key
  mapping::localization::PathLocalizerOptions localize;     // every localize.* key (γ1, γ2, top-k, ...)
  LogLevel log_level = LogLevel::kInfo;      // log-level
  uint32_t default_tail = 20;                // keyframes listed when a query gives no limit
  uint32_t max_tail = 4096;                  // the IDL bound of a keyframe list
  bool help = false;                         // --help: print the usage and exit
  bool print_config = false;                 // --print-config: print the options and exit

  // Every rule of every part, checked once here (the flags check types only). The message opens
  // with the broken option's key: "max-batch-delay-ms must be between 0 and 60000 ms, got -1",
  // "segmenter.st360.change.th must be in (0, 1)".
  Status Validate() const;
};

// Every option placegraphd reads, in the order --print-config prints them: its flags (the keys
// are the flag names without dashes), then the segmenter's members by their path in DaemonOptions
// ("segmenter.st360.change.change_threshold"). --config, --print-config and --help are actions,
// not options, and are not in it.
const options::OptionTable<DaemonOptions>& DaemonOptionTable();

// Every option `options` holds, `key = value  # comment` once formatted: what --print-config
// prints and the daemon logs at start. A pure function: a config file of these lines gives back
// the same options.
std::vector<options::OptionLine> DescribeDaemonOptions(const DaemonOptions& options);

// Parses `placegraphd` arguments (argv without the program name). A --config FILE is read first
// (lines `key = value`, `#` comments; the keys of DaemonOptionTable()), then the flags, which win.
// Errors: kInvalidArgument naming the flag, or the file, line and key, or (from Validate()) the
// key whose rule is broken.
Result<DaemonOptions> ParseDaemonArguments(const std::vector<std::string>& args);

// Applies a config file's settings (options::ParseConfigText's) to `options` in order, as
// ParseDaemonArguments does before the flags; Validate() is the caller's. Errors: kInvalidArgument
// naming the file, line and key (a file naming another config file among them).
Status ApplyConfigSettings(const std::vector<options::ConfigSetting>& settings, DaemonOptions& options);

// The usage text printed for --help and on a usage error.
std::string DaemonUsage();

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_DAEMON_OPTIONS_H_
