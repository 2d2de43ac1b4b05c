#include "client/eval/junction_map_evaluation.h"

#include <algorithm>
#include <array>
#include <cstdio>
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

Status ScoreBuiltJunctions(const sim::World& world, const JunctionMapEvaluationOptions& options, const EvalRun& run,
                           JunctionMapEvaluation& evaluation) {
  auto truth = TrueJunctions(world, options.run.simulation.semantics, options.run.seed, options.truth);
  if (!truth.ok()) return truth.status();
  evaluation.truth_in_plan = truth->size();
  evaluation.truth = VisitedJunctions(*truth, run.true_positions, options.visited_radius_m);
  evaluation.keyframes = run.keyframe_order.size();
  const std::vector<uint32_t> corridors = CorridorLabels(world, options.run.simulation.semantics, options.run.seed);
  evaluation.built_off_corridors = 0;
  for (const JunctionPoint& j : evaluation.built) {
    const uint32_t label = world.labels.LabelAt(j.position);
    if (std::find(corridors.begin(), corridors.end(), label) == corridors.end()) ++evaluation.built_off_corridors;
  }
  auto score = ScoreJunctionMap(evaluation.built, evaluation.truth, options.scorer);
  if (!score.ok()) return score.status();
  evaluation.score = std::move(score).value();
  return Status::Ok();
}

Result<JunctionMapEvaluation> EvaluateJunctionMap(const sim::World& world, const JunctionMapEvaluationOptions& options,
                                                  const JunctionReader& read) {
  if (Status s = options.Validate(); !s.ok()) return s;
  auto run = SimulateEvalRun(world, options.run);
  if (!run.ok()) return run.status();

  JunctionMapEvaluation evaluation;
  auto mapped = MapThroughDaemon(*run, options.daemon, [&](Client& client) -> Status {
    // Each robot waited until DDS delivered its scans (Client::WaitForDelivery) before this.
    auto built = ReadSettled(client, run->map_id, read, options);
    if (!built.ok()) return built.status();
    evaluation.built = std::move(built).value();
    return Status::Ok();
  });
  if (!mapped.ok()) return mapped.status();
  if (Status s = ScoreBuiltJunctions(world, options, *run, evaluation); !s.ok()) return s;
  return evaluation;
}

namespace {

// The junction types a map holds, in the order the confusion table lists them.
constexpr std::array<core::JunctionType, 4> kMapTypes = {core::JunctionType::kEnd, core::JunctionType::kT,
                                                         core::JunctionType::kL, core::JunctionType::kCross};
constexpr std::array<const char*, 4> kMapTypeNames = {"END", "T", "L", "CROSS"};

size_t Confused(const JunctionMapScore& score, core::JunctionType truth, core::JunctionType built) {
  return score.confusion[static_cast<size_t>(truth)][static_cast<size_t>(built)];
}

void PrintMissCauses(const JunctionMissCauses& m, std::ostream& out) {
  out << "  missed true junctions: " << m.unmatched_near << " with a built junction within 2 x the radius, "
      << m.not_admitted << " a candidate not admitted (no corridor place), " << m.low_support
      << " a candidate under min_support, " << m.below_n_min << " a candidate under N_min, " << m.no_cluster
      << " read but no candidate within the radius, " << m.read_as_none << " read NONE only, " << m.no_straight_scan
      << " no straight scan within 2.5 m\n";
}

}  // namespace

void WriteJunctionMissCauses(const JunctionMissCauses& m, cli::JsonWriter& json) {
  json.Key("map_miss_causes").BeginObject();
  json.Field("unmatched_near", static_cast<uint64_t>(m.unmatched_near))
      .Field("not_admitted", static_cast<uint64_t>(m.not_admitted))
      .Field("low_support", static_cast<uint64_t>(m.low_support))
      .Field("below_n_min", static_cast<uint64_t>(m.below_n_min))
      .Field("no_cluster", static_cast<uint64_t>(m.no_cluster))
      .Field("read_as_none", static_cast<uint64_t>(m.read_as_none))
      .Field("no_straight_scan", static_cast<uint64_t>(m.no_straight_scan));
  json.EndObject();
}

void WriteJunctionMapFields(const JunctionMapEvaluation& evaluation, cli::JsonWriter& json) {
  const JunctionMapScore& s = evaluation.score;
  json.Field("map_precision", s.precision)
      .Field("map_recall", s.recall)
      .Field("map_type_accuracy", s.type_accuracy)
      .Field("map_typed_recall", s.typed_recall)
      .Field("map_built", static_cast<uint64_t>(s.built))
      .Field("map_true", static_cast<uint64_t>(s.truth))
      .Field("map_true_in_plan", static_cast<uint64_t>(evaluation.truth_in_plan))
      .Field("map_matched", static_cast<uint64_t>(s.matched))
      .Field("map_built_off_corridors", static_cast<uint64_t>(evaluation.built_off_corridors));
  json.Key("map_confusion").BeginArray();
  for (const core::JunctionType truth : kMapTypes) {
    json.BeginArray();
    for (const core::JunctionType built : kMapTypes) json.Uint(Confused(s, truth, built));
    json.EndArray();
  }
  json.EndArray();
  if (evaluation.misses) WriteJunctionMissCauses(*evaluation.misses, json);
}

void PrintJunctionMap(const JunctionMapEvaluation& evaluation, std::ostream& out) {
  const JunctionMapScore& s = evaluation.score;
  char line[256];
  std::snprintf(line, sizeof(line),
                "junction map: %zu built, %zu true near the robots' paths (%zu in the plan), %zu matched within "
                "the radius: precision %.3f, recall %.3f, type accuracy %.3f, found with the right type %.3f\n",
                s.built, s.truth, evaluation.truth_in_plan, s.matched, s.precision, s.recall, s.type_accuracy,
                s.typed_recall);
  out << line << "  " << evaluation.built_off_corridors << " of the built junctions stand outside every corridor\n";
  auto histogram = [&](const char* what, const std::vector<JunctionPoint>& points) {
    out << "  " << what << ":";
    for (size_t t = 0; t < kMapTypes.size(); ++t) {
      out << " " << kMapTypeNames[t] << " "
          << std::count_if(points.begin(), points.end(), [&](const JunctionPoint& p) { return p.type == kMapTypes[t]; });
    }
    out << "\n";
  };
  histogram("built", evaluation.built);
  histogram("true", evaluation.truth);
  out << "  true \\ built";
  for (const char* name : kMapTypeNames) out << "\t" << name;
  out << "\n";
  for (size_t t = 0; t < kMapTypes.size(); ++t) {
    out << "  " << kMapTypeNames[t];
    for (const core::JunctionType built : kMapTypes) out << "\t" << Confused(s, kMapTypes[t], built);
    out << "\n";
  }
  if (evaluation.misses) PrintMissCauses(*evaluation.misses, out);
}

}  // namespace placegraph::eval
