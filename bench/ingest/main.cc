// placegraph-bench-ingest: N robots x M keyframes (200 landmark ids, 10 detections each) as fast
// as the transport takes them. Prints end-to-end committed keyframes/s and, measured in the same
// run, the two floors it is judged against; the last line is one JSON object.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/ingest/dds_floor.h"
#include "bench/ingest/end_to_end.h"
#include "bench/ingest/sample_set.h"
#include "bench/ingest/sqlite_floor.h"
#include "client/cli/flags.h"

namespace {

std::string SiblingPath(const char* argv0, const std::string& relative) {
  std::error_code ec;
  auto self = std::filesystem::canonical("/proc/self/exe", ec);
  if (ec) self = std::filesystem::absolute(argv0);
  return (self.parent_path() / relative).lexically_normal().string();
}

int Fail(const placegraph::Status& s) {
  std::fprintf(stderr, "placegraph-bench-ingest: %s\n", s.ToString().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace placegraph;
  cli::Flags flags;
  flags.DefineInt("robots", 3, 1, 64, "N", "robots publishing at once");
  flags.DefineInt("keyframes", 2000, 1, 1000000, "M", "keyframes per robot");
  flags.DefineInt("domain", 60, 0, 230, "N", "DDS domain (the next one is used as well)");
  flags.DefineChoice("dds", "fastdds", {"fastdds", "cyclonedds"}, "DDS vendor");
  flags.DefineString("work-dir", "", "DIR", "where databases and logs go (default: a temp dir)");
  flags.DefineString("daemon", "", "FILE", "placegraphd binary (default: the build's)");
  flags.DefineBool("help", "print this help");
  if (Status s = flags.Parse(std::vector<std::string>(argv + 1, argv + argc)); !s.ok()) {
    std::fprintf(stderr, "%s\n%s", s.message().c_str(), flags.Describe().c_str());
    return 2;
  }
  if (flags.GetBool("help")) {
    std::printf("usage: placegraph-bench-ingest [flags]\n%s", flags.Describe().c_str());
    return 0;
  }
  std::string work = flags.GetString("work-dir");
  if (work.empty()) {
    std::string pattern = (std::filesystem::temp_directory_path() / "placegraph-bench-XXXXXX").string();
    work = mkdtemp(pattern.data());
  }
  std::filesystem::create_directories(work);
  const auto vendor = *transport::ParseVendor(flags.GetString("dds"));
  const int domain = static_cast<int>(flags.GetInt("domain"));

  bench::SampleSetOptions set_options;
  set_options.robots = static_cast<int>(flags.GetInt("robots"));
  set_options.keyframes_per_robot = static_cast<int>(flags.GetInt("keyframes"));
  const auto samples = bench::MakeSampleSet(set_options);
  const double total = static_cast<double>(set_options.robots) * set_options.keyframes_per_robot;
  std::printf("ingest benchmark: %d robots x %d keyframes (%d landmark ids, %d detections each), %s\n",
              set_options.robots, set_options.keyframes_per_robot, set_options.landmarks,
              set_options.detections, flags.GetString("dds").c_str());

  auto sqlite_floor = bench::MeasureSqliteFloor(samples, work + "/floor.db", set_options.map_id);
  if (!sqlite_floor.ok()) return Fail(sqlite_floor.status());
  std::printf("  SQLite floor   %10.0f rows/s        (raw batched insert, 1000-row WAL transactions)\n",
              *sqlite_floor);

  auto dds_floor = bench::MeasureDdsFloor(samples, vendor, domain);
  if (!dds_floor.ok()) return Fail(dds_floor.status());
  std::printf("  DDS floor      %10.0f keyframes/s   (publisher to subscriber, no storage)\n", *dds_floor);

  bench::EndToEndOptions e2e_options;
  e2e_options.daemon_path =
      flags.GetString("daemon").empty() ? SiblingPath(argv[0], "../../service/daemon/placegraphd")
                                        : flags.GetString("daemon");
  e2e_options.work_dir = work;
  e2e_options.map_id = set_options.map_id;
  e2e_options.vendor = vendor;
  e2e_options.domain_id = domain + 1;
  auto e2e = bench::MeasureEndToEnd(samples, e2e_options);
  if (!e2e.ok()) return Fail(e2e.status());
  const double lower_floor = std::min(*sqlite_floor, *dds_floor);
  const double ratio = e2e->keyframes_per_second / lower_floor;
  std::printf("  end to end     %10.0f keyframes/s   (robots -> placegraphd -> SQLite commit -> ack)\n",
              e2e->keyframes_per_second);
  std::printf("  end to end / lower floor = %.2f (target >= 0.50); stored %llu of %.0f\n", ratio,
              static_cast<unsigned long long>(e2e->keyframes_stored), total);
  const bool complete = e2e->keyframes_stored == static_cast<uint64_t>(total);
  std::printf(
      "{\"benchmark\":\"ingest\",\"dds\":\"%s\",\"robots\":%d,\"keyframes_per_robot\":%d,"
      "\"sqlite_floor_rows_per_s\":%.0f,\"dds_floor_keyframes_per_s\":%.0f,"
      "\"end_to_end_keyframes_per_s\":%.0f,\"end_to_end_over_lower_floor\":%.3f,"
      "\"target_ratio\":0.5,\"meets_target\":%s,\"all_stored\":%s}\n",
      flags.GetString("dds").c_str(), set_options.robots, set_options.keyframes_per_robot,
      *sqlite_floor, *dds_floor, e2e->keyframes_per_second, ratio, ratio >= 0.5 ? "true" : "false",
      complete ? "true" : "false");
  return complete ? 0 : 1;
}
