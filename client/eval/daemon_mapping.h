// Runs a run through a real placegraphd over DDS: starts the daemon as a child process on a
// temporary database and its own domain, publishes every sample, waits for acks, reads the map.
#ifndef PLACEGRAPH_CLIENT_EVAL_DAEMON_MAPPING_H_
#define PLACEGRAPH_CLIENT_EVAL_DAEMON_MAPPING_H_

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "client/eval/daemon_map_reader.h"
#include "client/eval/eval_run.h"
#include "client/eval/segmenter_factory.h"
#include "service/core/service_messages.h"
#include "service/core/status.h"

namespace placegraph::eval {

// How the robots' samples reach the daemon. Each robot is its own participant publishing at once,
// as a fleet does; the plan varies what DDS would vary anyway, for the tests of order independence.
struct ArrivalPlan {
  // The robots start together and publish each sample at its keyframe's stamp (from the run's
  // first), this many times faster than real time, as a fleet does (so robots interleave by stamp).
  double speedup = 100.0;
  bool detections_first = false;  // each robot publishes a keyframe's detections and scans before it
  std::chrono::milliseconds stagger{0};  // robot i (in robot id order) starts i x this late
  int burst = 0;                  // robots pause 20 ms after every `burst` samples; 0: no pauses
  bool reverse_start = false;     // the robots start in reverse id order (with stagger)
};

struct DaemonRunOptions {
  std::filesystem::path placegraphd;            // the daemon binary (DefaultPlacegraphdPath())
  int domain = 77;                              // DDS domain of the private daemon, not a fleet's
  mapping::st360::Ablation ablation = mapping::st360::Ablation::kNone;          // placegraphd --ablate
  // The restarted daemon's --ablate (MapThroughDaemonAndRestart): another segmenter, as after an
  // upgrade. Unset: `ablation`.
  std::optional<mapping::st360::Ablation> restart_ablation;
  std::chrono::seconds start_timeout{20};       // until the daemon answers a status query
  std::chrono::seconds ack_timeout{120};        // until every keyframe is acknowledged
  std::chrono::milliseconds settle{600};        // places unchanged this long are final
  std::chrono::seconds settle_timeout{60};      // give up waiting for the places to settle
  ArrivalPlan arrival;                          // how the robots publish
  Status Validate() const;  // the binary exists, domain in [0, 232], every duration > 0
};

// Publishes `run` as its robots would: one placegraph::Client (participant) per robot, all
// publishing at once in threads, each its own samples in the run's order (as options.arrival
// varies it); waits for every robot's acks and until the daemon's places have settled, and returns
// the map it kept. The map does not depend on how DDS interleaves them (README "The map of a run").
// DDS participants load the loopback profile (FASTRTPS_DEFAULT_PROFILES_FILE, set to the source
// tree's deploy/dds/fastdds_loopback.xml when unset) and refuse anything else. The temporary
// folder is removed unless the run fails (its path is in the error). Errors: the daemon did not
// start or exited, kFailedPrecondition for a rejected sample, kTimeout waiting for acks, the
// query errors. A daemon that runs no place segmenter gives a map with no keyframe placed
// (DaemonMap::map.place_of empty): the caller decides what that means.
// `after_settled`, when set, runs once the places have settled, while the daemon still serves, with
// the client that published (to read what else the caller scores, the junctions); its error is
// the run's.
using AfterSettled = std::function<Status(Client& client)>;
Result<DaemonMap> MapThroughDaemon(const EvalRun& run, const DaemonRunOptions& options,
                                   const AfterSettled& after_settled = nullptr);

// The map before and after a restart: MapThroughDaemon's map, then placegraphd stopped (SIGTERM)
// and started again on the same file, and the map it rebuilt read once settled. Errors: as
// MapThroughDaemon's, for either daemon.
struct RestartedMaps {
  DaemonMap before;
  DaemonMap after;
  // The map events of the map the restarted daemon held (its history first) until `after` was
  // read.
  std::vector<core::MapEvent> events_after;
};
Result<RestartedMaps> MapThroughDaemonAndRestart(const EvalRun& run, const DaemonRunOptions& options);

// placegraphd beside this program in the build tree (../../service/daemon/placegraphd from
// client/eval/), else the first `placegraphd` on PATH, else empty.
std::filesystem::path DefaultPlacegraphdPath();

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_DAEMON_MAPPING_H_
