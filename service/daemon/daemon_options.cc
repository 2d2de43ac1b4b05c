#include "service/daemon/daemon_options.h"

#include <utility>

#include "service/daemon/localize_options.h"
#include "service/options/config_file.h"
#include "service/options/flags.h"

namespace placegraph::daemon {
namespace {

using options::Choice;
using options::Value;
using Table = options::OptionTable<DaemonOptions>;

// --no-mapping is the inverse of DaemonOptions::mapping.
options::Option<DaemonOptions> NoMapping() {
  options::Option<DaemonOptions> option;
  option.key = "no-mapping";
  option.member = "mapping";
  option.comment = "store keyframes only; build no places";
  option.kind = options::ValueKind::kBool;
  option.print = [](const DaemonOptions& o) { return options::Codec<bool>::Print(!o.mapping); };
  option.parse = [](DaemonOptions& o, std::string_view text) {
    bool off = false;
    if (Status s = options::Codec<bool>::Parse(text, off); !s.ok()) return s;
    o.mapping = !off;
    return Status::Ok();
  };
  return option;
}

// The daemon's own keys: its flags, named before the option tables were.
const Table& FlagTable() {
  static const Table table = {
      Value<DaemonOptions>("db", "store.path", [](DaemonOptions& o) -> auto& { return o.store.path; },
                           "SQLite map database (created when missing); required", "FILE"),
      Value<DaemonOptions>("domain", "transport.domain_id",
                           [](DaemonOptions& o) -> auto& { return o.transport.domain_id; }, "DDS domain id"),
      Choice<DaemonOptions>("dds", "vendor", [](DaemonOptions& o) -> auto& { return o.vendor; },
                            {"fastdds", "cyclonedds"}, [](const std::string& name) { return transport::ParseVendor(name); },
                            "DDS vendor"),
      Value<DaemonOptions>("security", "security_dir",
                           [](DaemonOptions& o) -> auto& { return o.security_dir; },
                           "DDS Security identity directory (certificate, key, governance, permissions); empty: off",
                           "DIR"),
      Value<DaemonOptions>("auto-create-maps", "ingest.auto_create_maps",
                           [](DaemonOptions& o) -> auto& { return o.ingest.auto_create_maps; },
                           "create a map on its first sample instead of rejecting it"),
      Choice<DaemonOptions>("log-level", "log_level", [](DaemonOptions& o) -> auto& { return o.log_level; },
                            {"debug", "info", "warning", "error"},
                            [](const std::string& name) { return ParseLogLevel(name); }, "stderr log level"),
      Value<DaemonOptions>("loopback-only", "transport.require_loopback",
                           [](DaemonOptions& o) -> auto& { return o.transport.require_loopback; },
                           "refuse to start unless the DDS profile is confined to loopback (tests, demo)"),
      Value<DaemonOptions>("max-batch-samples", "store.max_batch_samples",
                           [](DaemonOptions& o) -> auto& { return o.store.max_batch_samples; },
                           "samples per SQLite transaction"),
      Value<DaemonOptions>("max-batch-delay-ms", "store.max_batch_delay",
                           [](DaemonOptions& o) -> auto& { return o.store.max_batch_delay; },
                           "longest wait before a commit; 0: commit without waiting", "MS"),
      Value<DaemonOptions>("keyframe-wait-ms", "ingest.max_keyframe_wait",
                           [](DaemonOptions& o) -> auto& { return o.ingest.max_keyframe_wait; },
                           "longest a robot may send no keyframe while its detections, scans or loop closures wait", "MS"),
      Value<DaemonOptions>("class-count", "ingest.validation.class_count",
                           [](DaemonOptions& o) -> auto& { return o.ingest.validation.class_count; },
                           "size of the detector's class list (COCO has 80 classes)"),
      NoMapping(),
      Value<DaemonOptions>("junction-model", "junction_model",
                           [](DaemonOptions& o) -> auto& { return o.junction_model; },
                           "laser junction classifier model: a file, shipped (the repository's) or none (no junction layer)",
                           "FILE"),
      Choice<DaemonOptions>("ablate", "segmenter.ablation", [](DaemonOptions& o) -> auto& { return o.segmenter.ablation; },
                            mapping::st360::AblationNames(),
                            [](const std::string& name) { return mapping::st360::ParseAblation(name); },
                            "switch one part of the place segmenter off (360ST ablations)"),
  };
  return table;
}

// --config, --print-config and --help: what to do, not how to run.
void DefineActionFlags(options::Flags& flags) {
  flags.DefineString("config", "", "FILE", "config file of `key = value` lines, read before flags");
  flags.DefineBool("print-config", "print every option as a config file and exit");
  flags.DefineBool("help", "print this help");
}

}  // namespace

const options::OptionTable<DaemonOptions>& DaemonOptionTable() {
  static const Table table = [] {
    Table t = FlagTable();
    options::AddPart(t, "segmenter", &DaemonOptions::segmenter, mapping::PlaceSegmenterOptionTable());
    options::AddPart(t, "junctions", &DaemonOptions::junctions, mapping::junction_layer::JunctionLayerOptionTable());
    options::AddPart(t, "localize", &DaemonOptions::localize, LocalizeOptionTable());
    return t;
  }();
  return table;
}

Status DaemonOptions::Validate() const {
  const std::pair<const char*, Status> parts[] = {
      {"store", store.Validate()},
      {"transport", transport.Validate()},
      {"ingest", ingest.Validate()},
      {"segmenter", segmenter.Validate()},
      {"junctions", junctions.Validate()},
      {"localize", ValidateLocalizeOptions(localize)},
  };
  for (const auto& [part, status] : parts) {
    if (!status.ok()) {
      return options::NamingKeys(DaemonOptionTable(), InvalidArgument(std::string(part) + "." + status.message()));
    }
  }
  if (junction_model.empty()) return InvalidArgument("junction-model must name a file, shipped or none");
  if (default_tail == 0 || default_tail > max_tail) {
    return InvalidArgument("default_tail must be in [1, max_tail]");
  }
  return Status::Ok();
}

std::vector<options::OptionLine> DescribeDaemonOptions(const DaemonOptions& options) {
  return options::DescribeOptions(DaemonOptionTable(), options);
}

std::string DaemonUsage() {
  options::Flags flags;
  options::DefineFlags(FlagTable(), DaemonOptions{}, flags);
  DefineActionFlags(flags);
  return "usage: placegraphd --db FILE [--domain N] [--config FILE] [--auto-create-maps] "
         "[--log-level L] [--print-config]\n\n" +
         flags.Describe() +
         "  --segmenter.KEY VALUE  any segmenter key --print-config lists, e.g. "
         "--segmenter.st360.change.change_threshold 0.4\n"
         "  --junctions.KEY VALUE  any junction layer key --print-config lists, e.g. "
         "--junctions.clustering.d_max_m 3\n"
         "  --localize.KEY VALUE   any localization key --print-config lists, e.g. --localize.gamma1 0.01\n";
}

Status ApplyConfigSettings(const std::vector<options::ConfigSetting>& settings, DaemonOptions& options) {
  for (const options::ConfigSetting& setting : settings) {
    if (setting.key == "config") return InvalidArgument(setting.where + ": a config file cannot name another");
    if (Status s = options::SetOption(DaemonOptionTable(), options, setting.key, setting.value, setting.where);
        !s.ok()) {
      return s;
    }
  }
  return Status::Ok();
}

Result<DaemonOptions> ParseDaemonArguments(const std::vector<std::string>& args) {
  const Table& table = DaemonOptionTable();
  options::Flags flags;
  options::DefineFlags(table, DaemonOptions{}, flags);
  DefineActionFlags(flags);
  if (Status s = flags.Parse(args); !s.ok()) return s;
  if (!flags.positional().empty()) {
    return InvalidArgument("unexpected argument '" + flags.positional().front() + "'");
  }

  DaemonOptions o;
  if (flags.GetBool("help")) {
    o.help = true;
    return o;
  }
  if (const std::string& path = flags.GetString("config"); !path.empty()) {
    auto settings = options::ReadConfigFile(path);
    if (!settings.ok()) return settings.status();
    if (Status s = ApplyConfigSettings(*settings, o); !s.ok()) return s;
  }
  if (Status s = options::ApplyFlags(table, flags, o); !s.ok()) return s;
  if (!o.security_dir.empty()) {
    auto security = transport::LoadSecurityDirectory(o.security_dir);
    if (!security.ok()) return InvalidArgument("security: " + security.status().message());
    o.transport.security = std::move(*security);
  }
  o.print_config = flags.GetBool("print-config");
  if (Status s = o.Validate(); !s.ok()) return s;
  return o;
}

}  // namespace placegraph::daemon
