// Publishes a simulated run into placegraphd as placegraph-sim does (sim::PublishFleetRun: every
// robot from its own client and thread, matched first, in step on their clocks), then waits for
// the keyframes' acknowledgements and the other samples' delivery. Integration tests that map a
// generated building through the daemon share it.
#ifndef PLACEGRAPH_TESTS_INTEGRATION_PUBLISH_FLEET_H_
#define PLACEGRAPH_TESTS_INTEGRATION_PUBLISH_FLEET_H_

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "client/client.h"
#include "client/sim/sim_test_data.h"
#include "client/sim/fleet_publisher.h"
#include "client/sim/simulation_run.h"
#include "client/sim/world.h"
#include "service/core/place_graph.h"

namespace placegraph::testing {

// `robots` robots touring the small generated building of `seed` for map `map_id`, stamps from 1 s.
inline Result<sim::SimulationRun> SmallBuildingFleetRun(uint64_t seed, const std::string& map_id, int robots = 2) {
  auto world = sim::MakeGeneratedWorld(sim::testing::SmallBuildingOptions(seed), sim::LandmarkOptions{.seed = seed});
  if (!world.ok()) return world.status();
  sim::SimulationOptions options;
  options.seed = seed;
  options.fleet.tour.num_robots = robots;
  options.fleet.robot.map_id = map_id;
  options.fleet.robot.start_stamp_ns = 1'000'000'000;
  return sim::SimulateRun(*world, options);
}

// Errors: a client's, a publish's, or kTimeout when keyframes are unacknowledged after 120 s.
// `vectors` (may be null): a scene classifier's vector published right after its keyframe.
inline Status PublishFleet(const sim::SimulationRun& run, int domain, transport::Vendor vendor = transport::Vendor::kFastDds,
                           const std::string& name = "fleet-test",
                           const std::map<core::KeyframeRef, core::CategoryVector>* vectors = nullptr) {
  std::vector<std::unique_ptr<Client>> clients;
  for (const sim::RobotRun& robot : run.robots) {
    ClientOptions options;
    options.domain_id = domain;
    options.require_loopback = true;
    options.vendor = vendor;
    options.participant_name = name + "-" + robot.robot_id;
    auto client = Client::Create(options);
    if (!client.ok()) return client.status();
    clients.push_back(std::move(client).value());
  }
  std::vector<Client*> robots;
  for (auto& c : clients) robots.push_back(c.get());
  if (Status s = sim::PublishFleetRun(run, robots, vectors); !s.ok()) return s;
  for (auto& c : clients) {
    if (Status s = c->WaitForAcks(std::chrono::seconds(120)); !s.ok()) return s;
    // Detections, scans and vectors get no ack: wait until DDS delivered them before the client goes.
    if (Status s = c->WaitForDelivery(std::chrono::seconds(60)); !s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace placegraph::testing

#endif  // PLACEGRAPH_TESTS_INTEGRATION_PUBLISH_FLEET_H_
