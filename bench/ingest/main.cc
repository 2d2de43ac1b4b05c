// placegraph-bench-ingest: N robots x M keyframes (200 landmark ids, 10 detections each) as fast
// as the transport takes them. Prints, per DDS vendor (both unless --dds names one), end-to-end
// committed keyframes/s next to the floors measured in the same run (a raw SQLite batched insert,
// DDS delivery through the product's transport, the vendor's own raw throughput (raw_floor.h), and
// the vendor's request/reply round trip); the last line is one JSON object.
// It also runs itself as a child (--role floor-subscriber | rtt-server) for the DDS floors.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/common/flag_exit.h"
#include "bench/ingest/dds_floor.h"
#include "bench/ingest/end_to_end.h"
#include "bench/ingest/raw_floor.h"
#include "bench/ingest/round_trip_floor.h"
#include "bench/ingest/sample_set.h"
#include "bench/ingest/security_comparison.h"
#include "bench/ingest/sqlite_floor.h"
#include "bench/ingest/vendor_name.h"
#include "bench/ingest/vendor_report.h"
#include "service/options/flags.h"

namespace {

using namespace placegraph;

std::string SelfPath(const char* argv0) {
  std::error_code ec;
  auto self = std::filesystem::canonical("/proc/self/exe", ec);
  if (ec) self = std::filesystem::absolute(argv0);
  return self.string();
}

int Fail(const Status& s) {
  std::fprintf(stderr, "placegraph-bench-ingest: %s\n", s.ToString().c_str());
  return 1;
}

void DefineFlags(options::Flags& flags) {
  flags.DefineInt("robots", 3, 1, 64, "N", "robots publishing at once");
  flags.DefineInt("keyframes", 2000, 1, 1000000, "M", "keyframes per robot");
  flags.DefineInt("domain", 60, 0, 230, "N", "DDS domain (the next three are used as well)");
  flags.DefineString("dds", "", "fastdds|cyclonedds", "measure only this DDS vendor (default: both)");
  flags.DefineBool("both", "measure both DDS vendors (the default unless --dds is given)");
  flags.DefineInt("round-trip-ms", 2000, 100, 60000, "MS", "how long each round-trip floor runs");
  flags.DefineString("security", "", "PKI",
                     "also measure end to end (one robot) and the round trip with DDS Security: a "
                     "deploy/security/make-test-pki.sh directory holding robots bench-robot-1..N");
  flags.DefineString("work-dir", "", "DIR", "where databases and logs go (default: a temp dir)");
  flags.DefineString("daemon", "", "FILE", "placegraphd binary (default: the build's)");
  flags.DefineChoice("role", "bench", {"bench", "floor-subscriber", "rtt-server"},
                     "internal: the child roles of the DDS floors");
  flags.DefineInt("expect", 0, 0, INT64_MAX, "N", "internal: keyframes the floor subscriber waits for");
  flags.DefineBool("help", "print this help");
}

// --daemon, or the build's placegraphd beside this benchmark.
std::string DaemonPath(const options::Flags& flags, const std::string& self) {
  if (!flags.GetString("daemon").empty()) return flags.GetString("daemon");
  return (std::filesystem::path(self).parent_path() / "../../service/daemon/placegraphd")
      .lexically_normal()
      .string();
}

// Every figure of one vendor; the SQLite floor is shared.
Result<bench::VendorReport> MeasureVendor(transport::Vendor vendor,
                                          const std::vector<bench::RobotSamples>& samples,
                                          double sqlite_floor, const options::Flags& flags,
                                          const std::string& self, const std::string& work) {
  const int domain = static_cast<int>(flags.GetInt("domain"));
  bench::VendorReport report;
  report.vendor = vendor;
  bench::ChildRoleOptions child{vendor, domain, self, work};
  auto floor = bench::MeasureDdsFloor(samples, child);
  if (!floor.ok()) return floor.status();
  report.dds_floor_keyframes_per_s = *floor;

  bench::RawFloorOptions raw_options;
  raw_options.robots = static_cast<int>(samples.size());
  raw_options.keyframes = static_cast<int>(samples.front().keyframes.size());
  raw_options.keyframe_bytes = bench::WireBytes(samples.front().keyframes.front());
  raw_options.detection_bytes = bench::WireBytes(samples.front().detections.front());
  raw_options.domain_id = domain + 3;
  raw_options.fastdds_raw_path =
      (std::filesystem::path(self).parent_path() / "../fastdds_raw/placegraph-bench-fastdds-raw")
          .lexically_normal()
          .string();
  raw_options.work_dir = work;
  auto raw = bench::MeasureRawFloor(vendor, raw_options);
  if (!raw.ok()) return raw.status();
  report.raw_floor_keyframes_per_s = raw->keyframes_per_s;
  report.raw_floor_how = raw->how;

  bench::EndToEndOptions e2e_options;
  e2e_options.daemon_path = DaemonPath(flags, self);
  e2e_options.work_dir = work;
  e2e_options.map_id = bench::SampleSetOptions{}.map_id;
  e2e_options.vendor = vendor;
  e2e_options.domain_id = domain + 1;
  auto e2e = bench::MeasureEndToEnd(samples, e2e_options);
  if (!e2e.ok()) return e2e.status();
  report.end_to_end_keyframes_per_s = e2e->keyframes_per_second;
  report.keyframes_stored = e2e->keyframes_stored;
  for (const auto& r : samples) report.keyframes_expected += r.keyframes.size();
  report.end_to_end_over_lower_floor =
      e2e->keyframes_per_second / std::min(sqlite_floor, report.raw_floor_keyframes_per_s);
  report.end_to_end_over_dds_floor = e2e->keyframes_per_second / report.dds_floor_keyframes_per_s;

  child.domain_id = domain + 2;
  const std::chrono::milliseconds round_trip_time(flags.GetInt("round-trip-ms"));
  auto round_trip = bench::MeasureTransportRoundTrip(child, round_trip_time);
  if (!round_trip.ok()) return round_trip.status();
  report.transport_round_trip = *round_trip;
  if (vendor == transport::Vendor::kCycloneDds) {
    const int seconds = std::max<int>(2, static_cast<int>(round_trip_time.count() / 1000));
    auto ddsperf = bench::MeasureDdsperfRoundTrip(domain + 2, work, seconds);
    if (!ddsperf.ok()) return ddsperf.status();
    report.ddsperf_round_trip = *ddsperf;
  }
  return report;
}

// End to end with one robot (Cyclone DDS 0.10 takes one identity per domain and process) and the
// round trip, each without and then with DDS Security, for `vendor`.
Result<bench::SecurityComparison> MeasureSecurity(transport::Vendor vendor,
                                                  const std::vector<bench::RobotSamples>& samples,
                                                  const options::Flags& flags,
                                                  const std::string& self, const std::string& work) {
  const int domain = static_cast<int>(flags.GetInt("domain"));
  const std::string pki = std::filesystem::absolute(flags.GetString("security")).string();
  const std::vector<bench::RobotSamples> one_robot(samples.begin(), samples.begin() + 1);
  bench::SecurityComparison comparison;
  comparison.vendor = vendor;
  bench::EndToEndOptions e2e_options;
  e2e_options.daemon_path = DaemonPath(flags, self);
  e2e_options.work_dir = work;
  e2e_options.map_id = bench::SampleSetOptions{}.map_id;
  e2e_options.vendor = vendor;
  e2e_options.domain_id = domain + 1;
  for (const bool secure : {false, true}) {
    e2e_options.security_dir = secure ? pki : "";
    auto e2e = bench::MeasureEndToEnd(one_robot, e2e_options);
    if (!e2e.ok()) return e2e.status();
    if (e2e->keyframes_stored != one_robot.front().keyframes.size()) {
      return Internal("end to end" + std::string(secure ? " with security" : "") + " stored " +
                      std::to_string(e2e->keyframes_stored) + " keyframes");
    }
    (secure ? comparison.secure_keyframes_per_s : comparison.plain_keyframes_per_s) =
        e2e->keyframes_per_second;
  }
  // The plain round trip again, next to the secure one, so load on the machine hits both alike.
  for (const bool secure : {false, true}) {
    bench::ChildRoleOptions child{vendor, domain + 2, self, work, secure ? pki : ""};
    auto round_trip = bench::MeasureTransportRoundTrip(
        child, std::chrono::milliseconds(flags.GetInt("round-trip-ms")));
    if (!round_trip.ok()) return round_trip.status();
    (secure ? comparison.secure_round_trip : comparison.plain_round_trip) = *round_trip;
  }
  return comparison;
}

}  // namespace

int main(int argc, char** argv) {
  options::Flags flags;
  DefineFlags(flags);
  if (auto code = bench::ParseFlagsOrExit(flags, argc, argv, "placegraph-bench-ingest")) return *code;
  const std::string dds = flags.GetString("dds").empty() ? "fastdds" : flags.GetString("dds");
  const Result<transport::Vendor> parsed = transport::ParseVendor(dds);
  if (!parsed.ok()) {
    std::fprintf(stderr, "%s\n%s", parsed.status().message().c_str(), flags.Describe().c_str());
    return 2;
  }
  const transport::Vendor chosen = *parsed;
  const int domain = static_cast<int>(flags.GetInt("domain"));
  if (flags.GetString("role") == "floor-subscriber") {
    return bench::RunFloorSubscriber(chosen, domain, static_cast<size_t>(flags.GetInt("expect")));
  }
  if (flags.GetString("role") == "rtt-server") {
    return bench::RunRoundTripServer(chosen, domain, flags.GetString("security"));
  }

  std::string work = flags.GetString("work-dir");
  if (work.empty()) {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "placegraph-bench-XXXXXX").string();
    work = mkdtemp(pattern.data());
  }
  std::filesystem::create_directories(work);
  std::vector<transport::Vendor> vendors = {chosen};
  if (flags.GetBool("both") || flags.GetString("dds").empty()) {
    vendors = {transport::Vendor::kFastDds, transport::Vendor::kCycloneDds};
  }

  bench::SampleSetOptions set_options;
  set_options.robots = static_cast<int>(flags.GetInt("robots"));
  set_options.keyframes_per_robot = static_cast<int>(flags.GetInt("keyframes"));
  const auto samples = bench::MakeSampleSet(set_options);
  std::printf("ingest benchmark: %d robots x %d keyframes (%d landmark ids, %d detections each)\n",
              set_options.robots, set_options.keyframes_per_robot, set_options.landmarks,
              set_options.detections);
  auto sqlite_floor = bench::MeasureSqliteFloor(samples, work + "/floor.db", set_options.map_id);
  if (!sqlite_floor.ok()) return Fail(sqlite_floor.status());
  std::printf("  SQLite floor   %10.0f rows/s        (raw batched insert, 1000-row WAL "
              "transactions)\n",
              *sqlite_floor);
  std::fflush(stdout);

  std::string vendors_json, security_json, security_lines;
  bool meets_target = true, all_stored = true;
  for (transport::Vendor vendor : vendors) {
    auto report = MeasureVendor(vendor, samples, *sqlite_floor, flags, SelfPath(argv[0]), work);
    if (!report.ok()) return Fail(report.status());
    std::printf("%s", bench::FormatReport(*report).c_str());
    std::fflush(stdout);
    vendors_json += (vendors_json.empty() ? "" : ",") + bench::ReportJson(*report);
    meets_target = meets_target && report->meets_target();
    all_stored = all_stored && report->all_stored();
    if (flags.GetString("security").empty()) continue;
    auto secure = MeasureSecurity(vendor, samples, flags, SelfPath(argv[0]), work);
    if (!secure.ok()) return Fail(secure.status());
    security_lines += bench::FormatComparison(*secure);
    security_json += (security_json.empty() ? "" : ",") + bench::ComparisonJson(*secure);
  }
  if (!security_lines.empty()) std::printf("DDS Security, side by side:\n%s", security_lines.c_str());
  std::printf(
      "{\"benchmark\":\"ingest\",\"robots\":%d,\"keyframes_per_robot\":%d,"
      "\"sqlite_floor_rows_per_s\":%.0f,\"target_ratio\":%.1f,\"meets_target\":%s,"
      "\"all_stored\":%s,\"vendors\":[%s],\"security\":[%s]}\n",
      set_options.robots, set_options.keyframes_per_robot, *sqlite_floor, bench::kTargetRatio,
      meets_target ? "true" : "false", all_stored ? "true" : "false", vendors_json.c_str(),
      security_json.c_str());
  return all_stored ? 0 : 1;
}
