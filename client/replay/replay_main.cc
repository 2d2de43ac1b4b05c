// placegraph-replay-carmen: replays a CARMEN laser log (gzip'd or plain) into placegraphd as one
// robot: a keyframe every --keyframe-distance at the corrected pose, every scan joined to its
// keyframe, then waits for the acknowledgements and reports what was read, sent and refused.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "client/client.h"
#include "client/replay/carmen_log.h"
#include "client/replay/replay_plan.h"
#include "client/replay/scan_occupancy.h"
#include "client/sim/grid_io.h"
#include "service/options/flags.h"

namespace placegraph::replay {
namespace {

constexpr int kExitOk = 0, kExitFailed = 1, kExitUsage = 2;
constexpr size_t kErrorsShown = 10;
constexpr char kUsage[] = "usage: placegraph-replay-carmen LOG.gz --map M [flags]\n";

void DefineFlags(options::Flags& flags) {
  flags.DefineString("map", "", "M", "map id the samples go to (required)");
  flags.DefineString("robot", "carmen", "R", "robot id");
  flags.DefineChoice("dds", "fastdds", {"fastdds", "cyclonedds"}, "DDS vendor");
  flags.DefineInt("domain", 0, 0, 232, "N", "DDS domain id");
  flags.DefineInt("rate", 0, 0, 100000, "HZ", "scans per second (0: as fast as DDS takes them)");
  flags.DefineString("keyframe-distance", "0.5", "M", "a keyframe once the robot moved this far, m (0: every scan)");
  flags.DefineString("range-max", "0", "M", "beams at or beyond this read as no return, m (0: from the log, else 80)");
  flags.DefineInt("first-scan", 0, 0, INT64_MAX, "N", "skip the log's first N scans");
  flags.DefineInt("max-scans", 0, 0, INT64_MAX, "N", "replay at most N scans (0: all)");
  flags.DefineInt("ack-timeout-s", 120, 1, 86400, "S", "how long to wait for the last acknowledgements");
  flags.DefineString("map-out", "", "PREFIX",
                     "also write the grid the scans draw as PREFIX.yaml + PREFIX.pgm (for placegraph render --floorplan)");
  flags.DefineBool("create-map", "create the map first (succeeds if it exists)");
  flags.DefineBool("json", "end with one JSON line of the counts");
  flags.DefineBool("help", "print this help");
}

Status ParseReal(const options::Flags& flags, const char* name, double& value) {
  const std::string& text = flags.GetString(name);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !(value >= 0.0)) {
    return InvalidArgument(std::string("--") + name + " wants a number >= 0, got '" + text + "'");
  }
  return Status::Ok();
}

Result<ReplayOptions> OptionsFromFlags(const options::Flags& flags) {
  if (flags.positional().size() != 1) return InvalidArgument("name exactly one log file");
  if (flags.GetString("map").empty()) return InvalidArgument("--map is required");
  ReplayOptions o;
  o.map_id = flags.GetString("map");
  o.robot_id = flags.GetString("robot");
  if (Status s = ParseReal(flags, "keyframe-distance", o.keyframe_distance_m); !s.ok()) return s;
  if (Status s = ParseReal(flags, "range-max", o.range_max_m); !s.ok()) return s;
  o.first_scan = static_cast<size_t>(flags.GetInt("first-scan"));
  o.max_scans = static_cast<size_t>(flags.GetInt("max-scans"));
  o.start_stamp_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  if (Status s = o.Validate(); !s.ok()) return s;
  return o;
}

// The map_server map the plan's scans draw (scan_occupancy.h), as PREFIX.yaml and PREFIX.pgm.
Status WriteScanMap(const ReplayPlan& plan, const std::string& prefix) {
  std::vector<const core::Scan*> scans;
  for (const ReplaySample& s : plan.samples) {
    if (const auto* scan = std::get_if<core::Scan>(&s)) scans.push_back(scan);
  }
  Result<sim::OccupancyGrid> grid = OccupancyFromScans(scans, ScanOccupancyOptions{});
  if (!grid.ok()) return grid.status();
  if (Status s = sim::WriteMapYaml(*grid, prefix + ".yaml"); !s.ok()) return s;
  std::printf("placegraph-replay-carmen: wrote %s.yaml (%d x %d cells of %.2f m)\n", prefix.c_str(), grid->width(),
              grid->height(), grid->resolution());
  return Status::Ok();
}

Status Publish(Client& client, const ReplaySample& sample) {
  if (const auto* k = std::get_if<core::Keyframe>(&sample)) return client.PublishKeyframe(*k);
  return client.PublishScan(std::get<core::Scan>(sample));
}

int Run(const std::vector<std::string>& args) {
  options::Flags flags;
  DefineFlags(flags);
  if (Status s = flags.Parse(args); !s.ok()) {
    std::fprintf(stderr, "placegraph-replay-carmen: %s\n\n%s%s", s.message().c_str(), kUsage, flags.Describe().c_str());
    return kExitUsage;
  }
  if (flags.GetBool("help")) {
    std::printf("%s%s", kUsage, flags.Describe().c_str());
    return kExitOk;
  }
  Result<ReplayOptions> options = OptionsFromFlags(flags);
  if (!options.ok()) {
    std::fprintf(stderr, "placegraph-replay-carmen: %s\n\n%s%s", options.status().message().c_str(), kUsage,
                 flags.Describe().c_str());
    return kExitUsage;
  }
  const std::string path = flags.positional()[0];
  Result<CarmenLog> log = ReadCarmenLog(path);
  if (!log.ok()) {
    std::fprintf(stderr, "placegraph-replay-carmen: %s\n", log.status().ToString().c_str());
    return kExitFailed;
  }
  for (size_t i = 0; i < std::min(log->errors.size(), kErrorsShown); ++i) {
    std::fprintf(stderr, "placegraph-replay-carmen: %s:%zu: %s (line skipped)\n", path.c_str(), log->errors[i].line,
                 log->errors[i].message.c_str());
  }
  if (log->errors.size() > kErrorsShown) {
    std::fprintf(stderr, "placegraph-replay-carmen: ... and %zu more bad lines\n", log->errors.size() - kErrorsShown);
  }
  Result<ReplayPlan> plan = PlanReplay(*log, *options);
  if (!plan.ok()) {
    std::fprintf(stderr, "placegraph-replay-carmen: %s: %s\n", path.c_str(), plan.status().message().c_str());
    return kExitFailed;
  }
  const LaserGeometry& g = plan->geometry;
  std::printf("placegraph-replay-carmen: %s: %zu lines, %zu laser lines, %zu bad lines; replaying %zu %s scans of %zu "
              "beams from %.2f deg by %.3f deg (%s), range max %.2f m\n",
              path.c_str(), log->lines, log->scans.size() + log->errors.size(), log->errors.size(), plan->scans,
              plan->robot_laser ? "ROBOTLASER1" : "FLASER", plan->beams, g.angle_min_rad * 180.0 / 3.14159265358979,
              g.angle_increment_rad * 180.0 / 3.14159265358979, g.source.c_str(), g.range_max_m);

  if (const std::string prefix = flags.GetString("map-out"); !prefix.empty()) {
    if (Status s = WriteScanMap(*plan, prefix); !s.ok()) {
      std::fprintf(stderr, "placegraph-replay-carmen: --map-out: %s\n", s.ToString().c_str());
      return kExitFailed;
    }
  }
  ClientOptions client_options;
  client_options.vendor = *transport::ParseVendor(flags.GetString("dds"));
  client_options.domain_id = static_cast<int>(flags.GetInt("domain"));
  client_options.participant_name = "placegraph-replay-carmen-" + options->robot_id;
  auto client = Client::Create(client_options);
  if (!client.ok()) {
    std::fprintf(stderr, "placegraph-replay-carmen: %s\n", client.status().ToString().c_str());
    return kExitFailed;
  }
  if (flags.GetBool("create-map")) {
    auto created = (*client)->CreateMap(options->map_id);
    if (!created.ok()) {
      std::fprintf(stderr, "placegraph-replay-carmen: map create: %s\n", created.status().ToString().c_str());
      return kExitFailed;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const int64_t rate = flags.GetInt("rate");
  const auto period = rate > 0 ? std::chrono::nanoseconds(1'000'000'000 / rate) : std::chrono::nanoseconds(0);
  auto next = start;
  for (const ReplaySample& sample : plan->samples) {
    if (Status s = Publish(**client, sample); !s.ok()) {
      std::fprintf(stderr, "placegraph-replay-carmen: publish failed: %s\n", s.ToString().c_str());
      return kExitFailed;
    }
    if (rate > 0 && std::holds_alternative<core::Scan>(sample)) std::this_thread::sleep_until(next += period);
  }
  Status acked = (*client)->WaitForAcks(std::chrono::seconds(flags.GetInt("ack-timeout-s")));
  // Scans still in the writer's history when the participant closes would be lost.
  if (acked.ok()) acked = (*client)->WaitForDelivery(std::chrono::seconds(flags.GetInt("ack-timeout-s")));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  size_t rejected = 0;
  for (const core::Reject& r : (*client)->Rejects()) {
    if (r.robot_id != options->robot_id) continue;
    ++rejected;
    if (rejected <= kErrorsShown) std::fprintf(stderr, "placegraph-replay-carmen: reject: %s\n", r.message.c_str());
  }
  const unsigned long long last = (*client)->LastAcked(options->map_id, options->robot_id);
  std::printf("placegraph-replay-carmen: %s: published %zu keyframes and %zu scans in %.2f s; last acknowledged "
              "keyframe %llu, %zu rejected%s\n",
              options->robot_id.c_str(), plan->keyframes, plan->scans, seconds, last, rejected,
              acked.ok() ? "" : (" (" + acked.message() + ")").c_str());
  if (flags.GetBool("json")) {
    std::printf("{\"lines\": %zu, \"bad_lines\": %zu, \"scans\": %zu, \"keyframes\": %zu, \"beams\": %zu, "
                "\"no_return_beams\": %zu, \"last_acked\": %llu, \"rejected\": %zu, \"seconds\": %.3f}\n",
                log->lines, log->errors.size(), plan->scans, plan->keyframes, plan->beams, plan->no_return_beams, last,
                rejected, seconds);
  }
  return acked.ok() && rejected == 0 ? kExitOk : kExitFailed;
}

}  // namespace
}  // namespace placegraph::replay

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return placegraph::replay::Run(std::vector<std::string>(argv + 1, argv + argc));
}
