#include "client/sim/fleet_publisher.h"

#include <thread>

#include "client/sim/stamp_lockstep.h"

namespace placegraph::sim {
namespace {

using Clock = std::chrono::steady_clock;
// The writer side matched; the reader side of discovery (sent at the same moment) arrives soon after.
constexpr std::chrono::milliseconds kReaderMatchMargin{300};

Status Publish(Client& client, const SimulationEvent& event) {
  if (const auto* k = event.keyframe()) return client.PublishKeyframe(*k);
  if (const auto* d = event.detections()) return client.PublishDetections(*d);
  if (const auto* s = event.scan()) return client.PublishScan(*s);
  return client.PublishLoopClosure(*event.loop_closure());
}

Status PublishRobot(const RobotRun& robot, Client& client, const std::map<core::KeyframeRef, core::CategoryVector>* vectors,
                    const FleetPublishOptions& options, size_t index, StampLockstep& lockstep) {
  auto next = Clock::now();
  for (const SimulationEvent& e : robot.events) {
    lockstep.WaitToPublish(index, e.publish_ns);
    if (Status s = Publish(client, e); !s.ok()) return s;
    const core::Keyframe* k = e.keyframe();
    if (k == nullptr) continue;
    // The classifier looks at the keyframe's image: its vector follows the keyframe.
    if (vectors) {
      if (auto v = vectors->find({k->robot_id, k->keyframe_id}); v != vectors->end()) {
        if (Status s = client.PublishCategoryVector(v->second); !s.ok()) return s;
      }
    }
    if (options.after_keyframe) {
      if (Status s = options.after_keyframe(index, client, *k); !s.ok()) return s;
    }
    if (options.keyframe_period.count() > 0) std::this_thread::sleep_until(next += options.keyframe_period);
  }
  return Status::Ok();
}

}  // namespace

Status FleetPublishOptions::Validate() const {
  if (lockstep_window_ns < 0) return InvalidArgument("lockstep_window_ns must be >= 0");
  if (keyframe_period.count() < 0) return InvalidArgument("keyframe_period must be >= 0");
  if (match_timeout.count() <= 0) return InvalidArgument("match_timeout must be > 0 ms");
  return Status::Ok();
}

Status WaitForIngestReaders(Client& client, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (transport::Topic topic : {transport::Topic::kKeyframes, transport::Topic::kDetections, transport::Topic::kScans,
                                 transport::Topic::kLoopClosures, transport::Topic::kCategoryVectors}) {
    if (Status s = client.transport().Advertise(topic); !s.ok()) return s;
    while (client.transport().MatchedReaders(topic) == 0) {
      if (Clock::now() > deadline) return Timeout("placegraphd's reader of " + transport::TopicName(topic) + " did not match");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  std::this_thread::sleep_for(kReaderMatchMargin);
  return client.GetStatus().status();
}

Status PublishFleetRun(const SimulationRun& run, const std::vector<Client*>& clients,
                       const std::map<core::KeyframeRef, core::CategoryVector>* vectors,
                       const FleetPublishOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  if (clients.size() != run.robots.size()) return InvalidArgument("one client per robot of the run");
  if (clients.empty()) return Status::Ok();
  StampLockstep lockstep(clients.size(), options.lockstep_window_ns);
  std::vector<Status> results(clients.size());
  std::vector<std::thread> threads;
  for (size_t r = 0; r < clients.size(); ++r) {
    threads.emplace_back([&, r] {
      results[r] = WaitForIngestReaders(*clients[r], options.match_timeout);
      if (results[r].ok()) results[r] = PublishRobot(run.robots[r], *clients[r], vectors, options, r, lockstep);
      lockstep.Finish(r);
    });
  }
  for (std::thread& t : threads) t.join();
  for (const Status& s : results) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace placegraph::sim
