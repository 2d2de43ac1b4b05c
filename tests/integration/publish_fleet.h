// Publishes a simulated run into placegraphd as placegraph-sim does: every robot from its own
// client and thread, then waits for its keyframes' acknowledgements. Integration tests that map a
// generated building through the daemon share it.
#ifndef PLACEGRAPH_TESTS_INTEGRATION_PUBLISH_FLEET_H_
#define PLACEGRAPH_TESTS_INTEGRATION_PUBLISH_FLEET_H_

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "client/client.h"
#include "client/sim/simulation_run.h"

namespace placegraph::testing {

// Errors: a client's, a publish's, or kTimeout when keyframes are unacknowledged after 120 s.
inline Status PublishFleet(const sim::SimulationRun& run, int domain, transport::Vendor vendor = transport::Vendor::kFastDds,
                           const std::string& name = "fleet-test") {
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
        if (!s.ok()) {
          results[r] = s;
          return;
        }
      }
      results[r] = clients[r]->WaitForAcks(std::chrono::seconds(120));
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
