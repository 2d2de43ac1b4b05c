#include "client/eval/junction_map_evaluation.h"

#include <thread>

namespace placegraph::eval {
namespace {

using Clock = std::chrono::steady_clock;

bool SameJunctions(const std::vector<JunctionPoint>& a, const std::vector<JunctionPoint>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].type != b[i].type || (a[i].position - b[i].position).norm() > 1e-6) return false;
  }
  return true;
}

// Reads the junctions until they stay the same for `settle`: the layer clusters as scans arrive
// and may still be at work when every keyframe is acknowledged.
Result<std::vector<JunctionPoint>> ReadSettled(Client& client, const std::string& map_id, const JunctionReader& read,
                                               const JunctionMapEvaluationOptions& options) {
  const auto deadline = Clock::now() + options.settle_timeout;
  auto last = read(client, map_id);
  if (!last.ok()) return last;
  auto stable_since = Clock::now();
  while (Clock::now() - stable_since < options.settle) {
    if (Clock::now() > deadline) {
      return Timeout("the junctions of map '" + map_id + "' still changed after " +
                     std::to_string(options.settle_timeout.count()) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    auto next = read(client, map_id);
    if (!next.ok()) return next;
    if (!SameJunctions(*next, *last)) stable_since = Clock::now();
    last = std::move(next);
  }
  return last;
}

}  // namespace

sim::SlamErrorOptions RealisticSlamError() {
  sim::SlamErrorOptions slam;
  slam.drift_xy_m_per_sqrt_m = 0.02;
  slam.noise_xy_m = 0.03;
  return slam;
}

JunctionMapEvaluationOptions::JunctionMapEvaluationOptions() {
  run.robots = 3;
  run.map_id = "junctions";
  run.simulation.slam = RealisticSlamError();
  daemon.placegraphd = DefaultPlacegraphdPath();
}

Status JunctionMapEvaluationOptions::Validate() const {
  if (Status s = run.Validate(); !s.ok()) return s;
  if (Status s = run.simulation.Validate(); !s.ok()) return s;
  if (Status s = daemon.Validate(); !s.ok()) return s;
  if (Status s = truth.Validate(); !s.ok()) return s;
  if (Status s = scorer.Validate(); !s.ok()) return s;
  if (!(visited_radius_m > 0.0)) return InvalidArgument("visited_radius_m must be > 0");
  if (settle.count() <= 0 || settle_timeout.count() <= 0) return InvalidArgument("settle times must be > 0");
  return Status::Ok();
}

Result<JunctionMapEvaluation> EvaluateJunctionMap(const sim::World& world, const JunctionMapEvaluationOptions& options,
                                                  const JunctionReader& read) {
  if (Status s = options.Validate(); !s.ok()) return s;
  auto truth = TrueJunctions(world, options.run.simulation.semantics, options.run.seed, options.truth);
  if (!truth.ok()) return truth.status();
  auto run = SimulateEvalRun(world, options.run);
  if (!run.ok()) return run.status();

  JunctionMapEvaluation evaluation;
  evaluation.truth_in_plan = truth->size();
  evaluation.truth = VisitedJunctions(*truth, run->true_positions, options.visited_radius_m);
  evaluation.keyframes = run->keyframe_order.size();
  auto mapped = MapThroughDaemon(*run, options.daemon, [&](Client& client) -> Status {
    auto built = ReadSettled(client, run->map_id, read, options);
    if (!built.ok()) return built.status();
    evaluation.built = std::move(built).value();
    return Status::Ok();
  });
  if (!mapped.ok()) return mapped.status();
  auto score = ScoreJunctionMap(evaluation.built, evaluation.truth, options.scorer);
  if (!score.ok()) return score.status();
  evaluation.score = std::move(score).value();
  return evaluation;
}

}  // namespace placegraph::eval
