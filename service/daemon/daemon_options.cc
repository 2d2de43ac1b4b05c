#include "service/daemon/daemon_options.h"

#include <fstream>
#include <sstream>

#include "service/options/flags.h"

namespace placegraph::daemon {
namespace {

void DefineFlags(options::Flags& flags) {
  flags.DefineString("db", "", "FILE", "SQLite map database (created when missing); required");
  flags.DefineInt("domain", 0, 0, 232, "N", "DDS domain id");
  flags.DefineChoice("dds", "fastdds", {"fastdds", "cyclonedds"}, "DDS vendor");
  flags.DefineString("config", "", "FILE", "config file of `key = value` lines, read before flags");
  flags.DefineBool("auto-create-maps", "create a map on its first sample instead of rejecting it");
  flags.DefineChoice("log-level", "info", {"debug", "info", "warning", "error"}, "stderr log level");
  flags.DefineBool("loopback-only",
                   "refuse to start unless the DDS profile is confined to loopback (tests, demo)");
  flags.DefineInt("max-batch-samples", 1000, 1, 1000000, "N", "samples per SQLite transaction");
  flags.DefineInt("max-batch-delay-ms", 20, 1, 10000, "MS", "longest wait before a commit");
  flags.DefineInt("class-count", 80, 1, 65535, "N", "size of the detector's class list");
  flags.DefineBool("no-mapping", "store keyframes only; build no places");
  flags.DefineChoice("ablate", "none", {"none", "objects", "covisibility", "merge"},
                     "switch one part of the place segmenter off (360ST ablations)");
  flags.DefineBool("help", "print this help");
}

// Turns config lines into "--key=value" arguments placed before the real ones.
Result<std::vector<std::string>> ReadConfigFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return InvalidArgument("cannot read config file '" + path + "'");
  std::vector<std::string> args;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      return InvalidArgument(path + ":" + std::to_string(number) + ": expected `key = value`");
    }
    auto trim = [](std::string s) {
      const auto b = s.find_first_not_of(" \t\r");
      const auto e = s.find_last_not_of(" \t\r");
      return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    };
    const std::string key = trim(line.substr(0, eq));
    const std::string value = trim(line.substr(eq + 1));
    if (key == "config") return InvalidArgument(path + ": a config file cannot name another");
    args.push_back("--" + key + "=" + value);
  }
  return args;
}

}  // namespace

Status DaemonOptions::Validate() const {
  if (store.path.empty()) return InvalidArgument("--db FILE is required");
  if (Status s = store.Validate(); !s.ok()) return s;
  if (Status s = transport.Validate(); !s.ok()) return s;
  if (Status s = ingest.Validate(); !s.ok()) return s;
  if (Status s = segmenter.Validate(); !s.ok()) return s;
  if (default_tail == 0 || default_tail > max_tail) {
    return InvalidArgument("default_tail must be in [1, max_tail]");
  }
  return Status::Ok();
}

std::string DaemonUsage() {
  options::Flags flags;
  DefineFlags(flags);
  return "usage: placegraphd --db FILE [--domain N] [--config FILE] [--auto-create-maps] "
         "[--log-level L]\n\n" + flags.Describe();
}

Result<DaemonOptions> ParseDaemonArguments(const std::vector<std::string>& args) {
  options::Flags probe;
  DefineFlags(probe);
  if (Status s = probe.Parse(args); !s.ok()) return s;
  std::vector<std::string> all;
  if (!probe.GetString("config").empty()) {
    auto from_file = ReadConfigFile(probe.GetString("config"));
    if (!from_file.ok()) return from_file.status();
    all = std::move(from_file).value();
  }
  all.insert(all.end(), args.begin(), args.end());
  options::Flags flags;
  DefineFlags(flags);
  if (Status s = flags.Parse(all); !s.ok()) return s;
  if (!flags.positional().empty()) {
    return InvalidArgument("unexpected argument '" + flags.positional().front() + "'");
  }

  DaemonOptions o;
  if (flags.GetBool("help")) {
    o.help = true;
    return o;
  }
  o.store.path = flags.GetString("db");
  o.store.max_batch_samples = static_cast<size_t>(flags.GetInt("max-batch-samples"));
  o.store.max_batch_delay = std::chrono::milliseconds(flags.GetInt("max-batch-delay-ms"));
  o.transport.domain_id = static_cast<int>(flags.GetInt("domain"));
  o.transport.require_loopback = flags.GetBool("loopback-only");
  o.transport.participant_name = "placegraphd";
  o.vendor = *transport::ParseVendor(flags.GetString("dds"));
  o.ingest.auto_create_maps = flags.GetBool("auto-create-maps");
  o.ingest.validation.class_count = static_cast<size_t>(flags.GetInt("class-count"));
  o.log_level = *ParseLogLevel(flags.GetString("log-level"));
  o.mapping = !flags.GetBool("no-mapping");
  const std::string& ablate = flags.GetString("ablate");
  const auto ablation = ablate == "objects"        ? mapping::st360::Ablation::kNoObjects
                        : ablate == "covisibility" ? mapping::st360::Ablation::kNoCovisibility
                        : ablate == "merge"        ? mapping::st360::Ablation::kNoMerging
                                                   : mapping::st360::Ablation::kNone;
  o.segmenter.st360 = mapping::st360::WithAblation(o.segmenter.st360, ablation);
  if (Status s = o.Validate(); !s.ok()) return s;
  return o;
}

}  // namespace placegraph::daemon
