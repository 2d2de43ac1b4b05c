// placegraph-sim: simulates N robots in a building and either publishes what they send over
// DDS (one Client, one participant, per robot; exits once every keyframe is acknowledged) or,
// with --run-out, writes the whole run with its ground truth to a run file (no DDS).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "service/options/flags.h"
#include "client/client.h"
#include "client/sim/edge_block_report.h"
#include "client/sim/fleet_publisher.h"
#include "client/sim/grid_io.h"
#include "client/sim/run_category_vectors.h"
#include "client/sim/run_file/run_file.h"
#include "client/sim/sim_flags.h"
#include "client/sim/simulation_run.h"

namespace placegraph::sim {
namespace {

void DefineFlags(options::Flags& flags) {
  DefineSimulationFlags(flags);
  flags.DefineString("run-out", "", "FILE", "write the run and its ground truth to FILE instead of publishing");
  flags.DefineInt("start-ns", -1, -1, INT64_MAX, "NS",
                  "simulated clock at the start (-1: now when publishing, 0 for a run file)");
  flags.DefineInt("domain", 0, 0, 232, "N", "DDS domain id");
  flags.DefineChoice("dds", "fastdds", {"fastdds", "cyclonedds"}, "DDS vendor");
  flags.DefineString("security", "", "DIR",
                     "DDS Security: a directory of robot identity directories, DIR/<robot id>/ "
                     "(make-test-pki.sh's OUT/robots); empty: no DDS Security");
  flags.DefineInt("rate", 0, 0, 100000, "HZ", "keyframes per second per robot (0: as fast as DDS takes them, robots in step on their clocks)");
  flags.DefineInt("ack-timeout-s", 120, 1, 86400, "S", "how long to wait for the last acknowledgements");
  flags.DefineString("world-out", "", "PREFIX", "also write the building as PREFIX.yaml + PREFIX.pgm");
  flags.DefineBool("category-vectors", "also publish a scene classifier's vector per keyframe in a room "
                                      "(around its true category, over the default category list)");
  flags.DefineString("category-accuracy", "0.6", "A", "share of frames the simulated classifier gets right");
  flags.DefineString("block-edge-after", "", "KF:EDGE",
                     "robot-1 reports edge EDGE blocked on placegraph/v1/edge_states after publishing keyframe KF");
  flags.DefineString("block-reason", "blocked, reported by placegraph-sim", "TEXT", "the reason --block-edge-after reports");
  flags.DefineBool("help", "print this help");
}

// The classifier vectors to publish: none without --category-vectors.
Result<RunCategoryVectors> VectorsFromFlags(const options::Flags& flags, const SimulationRun& run) {
  if (!flags.GetBool("category-vectors")) return RunCategoryVectors{};
  CategoryVectorOptions classifier;
  const std::string& text = flags.GetString("category-accuracy");
  char* end = nullptr;
  classifier.accuracy = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') return InvalidArgument("--category-accuracy must be a number, got '" + text + "'");
  return DrawRunCategoryVectors(run, core::DefaultPlaceCategories(), classifier, run.seed);
}

void PrintSummary(const World& world, const SimulationRun& run) {
  size_t keyframes = 0, detections = 0, scans = 0, closures = 0;
  for (const RobotRun& robot : run.robots) {
    for (const SimulationEvent& e : robot.events) {
      keyframes += e.keyframe() ? 1 : 0;
      detections += e.detections() ? 1 : 0;
      scans += e.scan() ? 1 : 0;
      closures += e.loop_closure() ? 1 : 0;
    }
  }
  std::printf("placegraph-sim: %s, %zu rooms, %zu landmarks, %zu objects, %zu robots, %zu keyframes, "
              "%zu detection sets, %zu scans, %zu loop closures\n",
              world.name.c_str(), world.rooms.size(), world.landmarks.size(), run.truth.objects.size(),
              run.robots.size(), keyframes, detections, scans, closures);
}

// --block-edge-after, when given.
Result<std::optional<EdgeBlockAfter>> BlockFromFlags(const options::Flags& flags) {
  const std::string& text = flags.GetString("block-edge-after");
  if (text.empty()) return std::optional<EdgeBlockAfter>();
  auto block = ParseEdgeBlockAfter(text, flags.GetString("block-reason"));
  if (!block.ok()) return block.status();
  return std::optional<EdgeBlockAfter>(std::move(block).value());
}

// Publishes every robot's events from its own thread, in step with the others (PublishFleetRun), and
// waits for the acknowledgements.
int PublishRun(const options::Flags& flags, const SimulationRun& run, const std::optional<EdgeBlockAfter>& block) {
  Result<RunCategoryVectors> vectors = VectorsFromFlags(flags, run);
  if (!vectors.ok()) {
    std::fprintf(stderr, "placegraph-sim: %s\n", vectors.status().ToString().c_str());
    return 2;
  }
  std::atomic<bool> block_reported = false;
  ClientOptions client_options;
  client_options.vendor = *transport::ParseVendor(flags.GetString("dds"));
  client_options.domain_id = static_cast<int>(flags.GetInt("domain"));
  std::vector<std::unique_ptr<Client>> robots;
  for (const RobotRun& robot : run.robots) {
    client_options.participant_name = "placegraph-sim-" + robot.robot_id;
    if (const std::string& dir = flags.GetString("security"); !dir.empty()) {
      auto security = transport::LoadSecurityDirectory(dir + "/" + robot.robot_id);
      if (!security.ok()) {
        std::fprintf(stderr, "placegraph-sim: %s\n", security.status().ToString().c_str());
        return 2;
      }
      client_options.security = std::move(*security);
    }
    auto client = Client::Create(client_options);
    if (!client.ok()) {
      std::fprintf(stderr, "placegraph-sim: %s\n", client.status().ToString().c_str());
      return 1;
    }
    robots.push_back(std::move(client).value());
  }

  const int64_t rate = flags.GetInt("rate");
  const auto start = std::chrono::steady_clock::now();
  FleetPublishOptions publish;
  publish.keyframe_period = rate > 0 ? std::chrono::nanoseconds(1'000'000'000 / rate) : std::chrono::nanoseconds(0);
  std::vector<Client*> clients;
  for (auto& robot : robots) clients.push_back(robot.get());
  if (block) {
    publish.after_keyframe = [&](size_t robot, Client& client, const core::Keyframe& k) {
      if (robot != 0 || k.keyframe_id != block->keyframe_id) return Status::Ok();
      Status s = client.PublishEdgeState(BlockReport(*block, k));
      block_reported = s.ok();
      return s;
    };
  }
  if (Status s = PublishFleetRun(run, clients, &vectors->vectors, publish); !s.ok()) {
    std::fprintf(stderr, "placegraph-sim: publish failed: %s\n", s.ToString().c_str());
    return 1;
  }
  int exit_code = 0;
  if (block && !block_reported) {
    std::fprintf(stderr, "placegraph-sim: %s published no keyframe %llu: edge %llu not reported\n",
                 run.robots[0].robot_id.c_str(), static_cast<unsigned long long>(block->keyframe_id),
                 static_cast<unsigned long long>(block->edge_id));
    exit_code = 1;
  } else if (block) {
    std::printf("  %s reported edge %llu blocked after keyframe %llu\n", run.robots[0].robot_id.c_str(),
                static_cast<unsigned long long>(block->edge_id), static_cast<unsigned long long>(block->keyframe_id));
  }
  for (size_t r = 0; r < robots.size(); ++r) {
    const std::string& id = run.robots[r].robot_id;
    Status s = robots[r]->WaitForAcks(std::chrono::seconds(flags.GetInt("ack-timeout-s")));
    // Detections, scans and loop closures get no ack: exiting before DDS delivered them loses them.
    if (s.ok()) s = robots[r]->WaitForDelivery(std::chrono::seconds(flags.GetInt("ack-timeout-s")));
    if (!s.ok()) {
      std::fprintf(stderr, "placegraph-sim: %s: %s\n", id.c_str(), s.ToString().c_str());
      exit_code = 1;
    }
    const auto rejects = robots[r]->Rejects();
    const size_t mine = static_cast<size_t>(std::count_if(
        rejects.begin(), rejects.end(), [&](const core::Reject& j) { return j.robot_id == id; }));
    std::printf("  %s: %zu keyframes published, last acknowledged %llu, %zu rejected\n", id.c_str(),
                run.robots[r].keyframes.size(),
                static_cast<unsigned long long>(robots[r]->LastAcked(run.map_id, id)), mine);
    for (const core::Reject& j : rejects) {
      if (j.robot_id == id) std::fprintf(stderr, "    reject: %s\n", j.message.c_str());
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("placegraph-sim: all keyframes %s in %.2f s\n", exit_code == 0 ? "acknowledged" : "NOT acknowledged",
              seconds);
  return exit_code;
}

int Run(const std::vector<std::string>& args) {
  options::Flags flags;
  DefineFlags(flags);
  if (Status s = flags.Parse(args); !s.ok()) {
    std::fprintf(stderr, "placegraph-sim: %s\n\nusage: placegraph-sim [flags]\n%s", s.message().c_str(),
                 flags.Describe().c_str());
    return 2;
  }
  if (flags.GetBool("help")) {
    std::printf("usage: placegraph-sim [flags]\n%s", flags.Describe().c_str());
    return 0;
  }
  Result<SimulationOptions> options = SimulationOptionsFromFlags(flags);
  if (!options.ok()) {
    std::fprintf(stderr, "placegraph-sim: %s\n", options.status().ToString().c_str());
    return 2;
  }
  const Result<std::optional<EdgeBlockAfter>> block = BlockFromFlags(flags);
  if (!block.ok() || (*block && !flags.GetString("run-out").empty())) {
    std::fprintf(stderr, "placegraph-sim: %s\n",
                 block.ok() ? "--block-edge-after publishes over DDS: not with --run-out"
                            : block.status().ToString().c_str());
    return 2;
  }
  auto world = WorldFromFlags(flags);
  if (!world.ok()) {
    std::fprintf(stderr, "placegraph-sim: %s\n", world.status().ToString().c_str());
    return 1;
  }
  if (!flags.GetString("world-out").empty()) {
    const std::string yaml = flags.GetString("world-out") + ".yaml";
    if (Status s = WriteMapYaml(world->grid, yaml); !s.ok()) {
      std::fprintf(stderr, "placegraph-sim: %s\n", s.ToString().c_str());
      return 1;
    }
  }
  const std::string run_out = flags.GetString("run-out");
  const int64_t start_ns = flags.GetInt("start-ns");
  // A run file must not depend on the wall clock: same flags, same bytes.
  options->fleet.robot.start_stamp_ns =
      start_ns >= 0 ? start_ns
      : run_out.empty() ? std::chrono::duration_cast<std::chrono::nanoseconds>(
                              std::chrono::system_clock::now().time_since_epoch())
                              .count()
                        : 0;
  auto run = SimulateRun(*world, *options);
  if (!run.ok()) {
    std::fprintf(stderr, "placegraph-sim: %s\n", run.status().ToString().c_str());
    return 1;
  }
  PrintSummary(*world, *run);
  if (!run_out.empty()) {
    if (Status s = run_file::WriteRunFile(*run, run_out); !s.ok()) {
      std::fprintf(stderr, "placegraph-sim: %s\n", s.ToString().c_str());
      return 1;
    }
    std::printf("placegraph-sim: run written to %s\n", run_out.c_str());
    return 0;
  }
  return PublishRun(flags, *run, *block);
}

}  // namespace
}  // namespace placegraph::sim

int main(int argc, char** argv) {
  // Line by line even into a file or pipe: what a run printed survives its being killed.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return placegraph::sim::Run(std::vector<std::string>(argv + 1, argv + argc));
}
