// placegraph-sim: drives N simulated robots through a building over DDS, one Client (one DDS
// participant) per robot, and exits once every robot's keyframes are acknowledged.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "client/cli/flags.h"
#include "client/client.h"
#include "client/sim/fleet_simulator.h"
#include "client/sim/grid_io.h"
#include "client/sim/world.h"

namespace placegraph::sim {
namespace {

void DefineFlags(cli::Flags& flags) {
  flags.DefineString("world", "", "FILE",
                     "building: a ROS map YAML or a floor-plan PNG (0.05 m/px); default: generated from --seed");
  flags.DefineInt("robots", 3, 1, 64, "N", "robots in the fleet");
  flags.DefineInt("seed", 1, 0, INT64_MAX, "S", "seed of the building, starts and tours");
  flags.DefineString("map", "sim", "M", "map id the keyframes go to (create it first)");
  flags.DefineInt("domain", 0, 0, 232, "N", "DDS domain id");
  flags.DefineChoice("dds", "fastdds", {"fastdds", "cyclonedds"}, "DDS vendor");
  flags.DefineInt("rate", 0, 0, 100000, "HZ", "keyframes per second per robot (0: as fast as DDS takes them)");
  flags.DefineInt("ack-timeout-s", 120, 1, 86400, "S", "how long to wait for the last acknowledgements");
  flags.DefineString("world-out", "", "PREFIX", "also write the building as PREFIX.yaml + PREFIX.pgm");
  flags.DefineBool("help", "print this help");
}

Result<World> LoadWorld(const cli::Flags& flags) {
  LandmarkOptions landmarks;
  landmarks.seed = static_cast<uint64_t>(flags.GetInt("seed"));
  const std::filesystem::path path = flags.GetString("world");
  if (path.empty()) {
    BuildingOptions building;
    building.seed = static_cast<uint64_t>(flags.GetInt("seed"));
    return MakeGeneratedWorld(building, landmarks);
  }
  if (path.extension() == ".yaml" || path.extension() == ".yml") return LoadYamlWorld(path, landmarks);
  const auto gt = GroundTruthPathFor(path);
  return LoadFloorPlanWorld(path, landmarks,
                            std::filesystem::exists(gt) ? std::optional(gt) : std::nullopt);
}

int Run(const std::vector<std::string>& args) {
  cli::Flags flags;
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
  auto world = LoadWorld(flags);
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

  FleetOptions fleet_options;
  fleet_options.tour.num_robots = static_cast<int>(flags.GetInt("robots"));
  fleet_options.tour.seed = static_cast<uint64_t>(flags.GetInt("seed"));
  fleet_options.robot.map_id = flags.GetString("map");
  fleet_options.robot.start_stamp_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                           std::chrono::system_clock::now().time_since_epoch())
                                           .count();
  auto tours = SimulateFleet(*world, fleet_options);
  if (!tours.ok()) {
    std::fprintf(stderr, "placegraph-sim: %s\n", tours.status().ToString().c_str());
    return 1;
  }
  size_t total = 0;
  for (const auto& t : *tours) total += t.size();
  std::printf("placegraph-sim: %s, %zu rooms, %zu landmarks, %d robots, %zu keyframes\n",
              world->name.c_str(), world->rooms.size(), world->landmarks.size(),
              fleet_options.tour.num_robots, total);

  ClientOptions client_options;
  client_options.vendor = *transport::ParseVendor(flags.GetString("dds"));
  client_options.domain_id = static_cast<int>(flags.GetInt("domain"));
  std::vector<std::unique_ptr<Client>> robots;
  for (int r = 0; r < fleet_options.tour.num_robots; ++r) {
    client_options.participant_name = "placegraph-sim-robot-" + std::to_string(r + 1);
    auto client = Client::Create(client_options);
    if (!client.ok()) {
      std::fprintf(stderr, "placegraph-sim: %s\n", client.status().ToString().c_str());
      return 1;
    }
    robots.push_back(std::move(client).value());
  }

  const int64_t rate = flags.GetInt("rate");
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> threads;
  std::vector<Status> failures(robots.size());
  for (size_t r = 0; r < robots.size(); ++r) {
    threads.emplace_back([&, r] {
      const auto period = rate > 0 ? std::chrono::nanoseconds(1'000'000'000 / rate) : std::chrono::nanoseconds(0);
      auto next = std::chrono::steady_clock::now();
      for (const SimulatedKeyframe& k : (*tours)[r]) {
        if (Status s = robots[r]->PublishKeyframe(k.keyframe); !s.ok()) {
          failures[r] = s;
          return;
        }
        if (rate > 0) std::this_thread::sleep_until(next += period);
      }
    });
  }
  for (auto& t : threads) t.join();
  for (const Status& f : failures) {
    if (!f.ok()) {
      std::fprintf(stderr, "placegraph-sim: publish failed: %s\n", f.ToString().c_str());
      return 1;
    }
  }
  int exit_code = 0;
  for (size_t r = 0; r < robots.size(); ++r) {
    const std::string id = "robot-" + std::to_string(r + 1);
    Status s = robots[r]->WaitForAcks(std::chrono::seconds(flags.GetInt("ack-timeout-s")));
    if (!s.ok()) {
      std::fprintf(stderr, "placegraph-sim: %s: %s\n", id.c_str(), s.ToString().c_str());
      exit_code = 1;
    }
    const auto rejects = robots[r]->Rejects();
    const size_t mine = static_cast<size_t>(std::count_if(
        rejects.begin(), rejects.end(), [&](const core::Reject& j) { return j.robot_id == id; }));
    std::printf("  %s: %zu keyframes published, last acknowledged %llu, %zu rejected\n", id.c_str(),
                (*tours)[r].size(),
                static_cast<unsigned long long>(robots[r]->LastAcked(flags.GetString("map"), id)), mine);
    for (const core::Reject& j : rejects) {
      if (j.robot_id == id) std::fprintf(stderr, "    reject: %s\n", j.message.c_str());
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("placegraph-sim: all keyframes %s in %.2f s\n", exit_code == 0 ? "acknowledged" : "NOT acknowledged",
              seconds);
  return exit_code;
}

}  // namespace
}  // namespace placegraph::sim

int main(int argc, char** argv) {
  return placegraph::sim::Run(std::vector<std::string>(argv + 1, argv + argc));
}
