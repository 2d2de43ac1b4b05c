#include "bench/ingest/raw_floor.h"

#include <memory>
#include <regex>
#include <sstream>
#include <vector>

#include "bench/common/median.h"
#include "bench/ingest/find_program.h"
#include "client/process/child_process.h"

namespace placegraph::bench {
namespace {

Result<RawFloor> Ddsperf(const RawFloorOptions& options) {
  const std::string ddsperf = FindProgram("ddsperf");
  if (ddsperf.empty()) return Unavailable("ddsperf not found (install cyclonedds-tools)");
  transport::TransportOptions guard_options;
  guard_options.domain_id = options.domain_id;
  if (Status guard = transport::CheckLoopbackConfinement(transport::Vendor::kCycloneDds, guard_options);
      !guard.ok()) {
    return guard;
  }
  const std::string domain = std::to_string(options.domain_id);
  const std::string size = std::to_string((options.keyframe_bytes + options.detection_bytes) / 2);
  // The subscriber outlives the publishers; -1 prints its rate every second.
  process::ChildProcess sub({ddsperf, "-1", "-k", "all", "-i", domain, "-D",
                             std::to_string(options.seconds + 3), "sub"},
                            options.work_dir + "/ddsperf-sub");
  std::vector<std::unique_ptr<process::ChildProcess>> pubs;
  for (int i = 0; i < options.robots; ++i) {
    pubs.push_back(std::make_unique<process::ChildProcess>(
        std::vector<std::string>{ddsperf, "-k", "all", "-i", domain, "-D",
                                 std::to_string(options.seconds), "pub", "size", size},
        options.work_dir + "/ddsperf-pub-" + std::to_string(i + 1)));
  }
  for (auto& pub : pubs) pub->Wait(std::chrono::seconds(options.seconds + 10));
  sub.Wait(std::chrono::seconds(10));
  // "[pid] 3.007  size 1035 total 108558 lost 0 delta 59532 lost 0 rate 59.27 kS/s ..."
  const std::regex line(R"(size \d+ total \d+ lost \d+ delta \d+ lost \d+ rate ([0-9.]+) kS/s)");
  std::vector<double> rates;
  std::istringstream lines(sub.Stdout());
  std::string text;
  std::smatch m;
  while (std::getline(lines, text)) {
    if (std::regex_search(text, m, line) && std::stod(m[1]) > 0) rates.push_back(std::stod(m[1]) * 1000);
  }
  // The first second includes discovery, the last the publishers' end.
  if (rates.size() < 3) return Unavailable("ddsperf sub reported too little: " + sub.Stdout() + sub.Stderr());
  rates = std::vector<double>(rates.begin() + 1, rates.end() - 1);
  RawFloor floor;
  floor.keyframes_per_s = Median(rates) / 2;
  floor.how = "ddsperf, " + std::to_string(options.robots) + " pub processes (reliable keep-all, " +
              size + "-byte samples) to one sub, median per-second rate / 2";
  return floor;
}

Result<RawFloor> FastDdsRaw(const RawFloorOptions& options) {
  process::RunResult run = process::Run(
      {options.fastdds_raw_path, "--robots", std::to_string(options.robots), "--keyframes",
       std::to_string(options.keyframes), "--keyframe-bytes", std::to_string(options.keyframe_bytes),
       "--detection-bytes", std::to_string(options.detection_bytes), "--domain",
       std::to_string(options.domain_id)},
      options.work_dir + "/fastdds-raw", std::chrono::seconds(180));
  const std::regex figure(R"("keyframes_per_s":([0-9.]+))");
  std::smatch m;
  if (run.exit_code != 0 || !std::regex_search(run.out, m, figure)) {
    return Unavailable("placegraph-bench-fastdds-raw failed (" + std::to_string(run.exit_code) +
                       "): " + run.err);
  }
  RawFloor floor;
  floor.keyframes_per_s = std::stod(m[1]);
  floor.how = "placegraph-bench-fastdds-raw, " + std::to_string(options.robots) +
              " publishers (reliable keep-all, synchronous), keyframe + detection sizes";
  return floor;
}

}  // namespace

Result<RawFloor> MeasureRawFloor(transport::Vendor vendor, const RawFloorOptions& options) {
  return vendor == transport::Vendor::kCycloneDds ? Ddsperf(options) : FastDdsRaw(options);
}

}  // namespace placegraph::bench
