// Publishes a simulated run into placegraphd the way a fleet does: every robot from its own client
// and thread, all matched before any publishes, in step on their clocks (StampLockstep) however
// fast DDS takes them. placegraph-sim and the integration tests use it.
#ifndef PLACEGRAPH_CLIENT_SIM_FLEET_PUBLISHER_H_
#define PLACEGRAPH_CLIENT_SIM_FLEET_PUBLISHER_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "client/client.h"
#include "client/sim/simulation_run.h"
#include "service/core/ingest_messages.h"
#include "service/core/place_graph.h"

namespace placegraph::sim {

struct FleetPublishOptions {
  // A robot runs at most this far (robot clock) ahead of the slowest one still publishing; the
  // sequencer waits for robots behind by less than its watermark (5 s), so the map is the run's.
  int64_t lockstep_window_ns = 1'000'000'000;
  // Wall time between one robot's keyframes; 0: as fast as DDS takes them.
  std::chrono::nanoseconds keyframe_period{0};
  // How long each robot waits for placegraphd's ingest readers to match before publishing.
  std::chrono::milliseconds match_timeout{20'000};
  // Called on robot `robot`'s thread right after each of its keyframes (and vector) went out, e.g.
  // placegraph-sim's --block-edge-after; an error stops that robot. Empty: nothing.
  std::function<Status(size_t robot, Client& client, const core::Keyframe& keyframe)> after_keyframe;

  // Names the broken rule: lockstep_window_ns >= 0, keyframe_period >= 0, match_timeout > 0.
  Status Validate() const;
};

// Creates `client`'s ingest writers and blocks until placegraphd's readers match them and the
// service answers a status query. A writer made on the first publish would hold its first samples
// until matching while one matched earlier went ahead: the daemon would see the run out of order.
Status WaitForIngestReaders(Client& client, std::chrono::milliseconds timeout);

// Publishes `run.robots[r]` through `clients[r]` (one per robot), each robot's classifier vector
// (`vectors`, may be null) right after its keyframe. Returns the first robot's error; it does not
// wait for acknowledgements (Client::WaitForAcks, WaitForDelivery).
Status PublishFleetRun(const SimulationRun& run, const std::vector<Client*>& clients,
                       const std::map<core::KeyframeRef, core::CategoryVector>* vectors,
                       const FleetPublishOptions& options = {});

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_FLEET_PUBLISHER_H_
