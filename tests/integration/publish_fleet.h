// Publishes a simulated run into placegraphd as placegraph-sim does: every robot from its own
// client and thread, then waits for its keyframes' acknowledgements. Integration tests that map a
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
  std::vector<Status> results(clients.size());
  std::vector<std::thread> threads;
  for (size_t r = 0; r < clients.size(); ++r) {
    threads.emplace_back([&, r] {
      for (const sim::SimulationEvent& e : run.robots[r].events) {
        Status s = e.keyframe() ? clients[r]->PublishKeyframe(*e.keyframe())
                   : e.detections() ? clients[r]->PublishDetections(*e.detections())
                   : e.scan() ? clients[r]->PublishScan(*e.scan())
                              : clients[r]->PublishLoopClosure(*e.loop_closure());
        const core::Keyframe* k = e.keyframe();
        if (s.ok() && k && vectors) {
          if (auto v = vectors->find({k->robot_id, k->keyframe_id}); v != vectors->end()) {
            s = clients[r]->PublishCategoryVector(v->second);
          }
        }
        if (!s.ok()) {
          results[r] = s;
          return;
        }
      }
      results[r] = clients[r]->WaitForAcks(std::chrono::seconds(120));
      // Vectors get no ack: wait until DDS delivered them before the client goes.
      if (results[r].ok() && vectors) results[r] = clients[r]->WaitForDelivery(std::chrono::seconds(60));
    });
  }
  for (std::thread& t : threads) t.join();
  for (const Status& s : results) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace placegraph::testing

#endif  // PLACEGRAPH_TESTS_INTEGRATION_PUBLISH_FLEET_H_
