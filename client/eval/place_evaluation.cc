#include "client/eval/place_evaluation.h"

#include <chrono>
#include <cstdio>

#include "client/eval/category_scorer.h"
#include "client/eval/mapped_run.h"
#include "client/eval/offline_mapping.h"
#include "client/eval/place_render.h"

namespace placegraph::eval {
namespace {

constexpr size_t kMaxMapIdNameChars = 40;  // map ids are at most 64 characters on the wire

struct MappedSeed {
  MappedRun map;
  double seconds = 0.0;
};

Result<MappedSeed> Map(const EvalRun& run, const PlaceEvaluationOptions& options, const SegmenterFactory& segmenters) {
  const auto start = std::chrono::steady_clock::now();
  MappedSeed mapped;
  if (options.via_daemon) {
    DaemonRunOptions daemon = options.daemon;
    daemon.ablation = options.ablation;
    auto daemon_map = MapThroughDaemon(run, daemon);
    if (!daemon_map.ok()) return daemon_map.status();
    if (daemon_map->map.place_of.empty()) {
      return FailedPrecondition("placegraphd placed none of the " + std::to_string(daemon_map->keyframes.size()) +
                                " keyframes of map '" + run.map_id + "' (" + std::to_string(daemon_map->places.size()) +
                                " places listed): it runs no place segmenter yet");
    }
    mapped.map = std::move(daemon_map->map);
  } else {
    auto segmenter = segmenters(options.ablation);
    if (!segmenter.ok()) return segmenter.status();
    mapped.map = MapOffline(run, **segmenter);
  }
  mapped.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return mapped;
}

Status Render(const sim::World& world, const EvalRun& run, const MappedRun& map, const PlaceScore& score,
              const PlaceEvaluationOptions& options) {
  std::vector<RenderedKeyframe> keyframes;
  for (const RunSample& sample : run.samples) {
    const core::Keyframe* k = KeyframeOf(sample);
    if (k == nullptr) continue;
    RenderedKeyframe r;
    r.robot_id = k->robot_id;
    r.position = k->pose.translation.head<2>();
    r.relocalized = k->tracking == core::TrackingState::kRelocalized;
    if (auto it = map.place_of.find({k->robot_id, k->keyframe_id}); it != map.place_of.end()) r.place_id = it->second;
    keyframes.push_back(std::move(r));
  }
  RenderOptions render;
  char title[200];
  std::snprintf(title, sizeof title, "%s seed %llu: %lld places, %lld rooms, TP %lld FP %lld FN %lld, P %.2f R %.2f RR %.2f",
                world.name.c_str(), static_cast<unsigned long long>(options.seed), static_cast<long long>(score.ntn),
                static_cast<long long>(score.rtn), static_cast<long long>(score.tp), static_cast<long long>(score.fp),
                static_cast<long long>(score.fn), score.precision, score.recall, score.rr);
  render.title = title;
  return RenderPlaces(world, keyframes, map.edges, score.nodes, options.png, render);
}

}  // namespace

Status PlaceEvaluationOptions::Validate() const {
  if (robots < 1 || robots > 64) return InvalidArgument("robots must be in [1, 64], got " + std::to_string(robots));
  if (repeat < 1 || repeat > 1000) return InvalidArgument("repeat must be in [1, 1000], got " + std::to_string(repeat));
  if (plan.floorplan.empty()) return InvalidArgument("a floor plan is required (--floorplan)");
  if (plan.ground_truth.empty()) return InvalidArgument("a ground-truth image is required (--gt)");
  return via_daemon ? daemon.Validate() : Status::Ok();
}

Result<PlaceEvaluation> EvaluatePlaces(const PlaceEvaluationOptions& options, const SegmenterFactory& segmenters) {
  if (Status s = options.Validate(); !s.ok()) return s;
  PlaceEvaluation evaluation;
  std::vector<PlaceScore> scores;
  for (int i = 0; i < options.repeat; ++i) {
    const uint64_t seed = options.seed + static_cast<uint64_t>(i);
    auto world = LoadPlanWorld(options.plan, seed);
    if (!world.ok()) return world.status();
    evaluation.plan = world->name;
    RunOptions run_options;
    run_options.robots = options.robots;
    run_options.seed = seed;
    sim::ApplySensorProfile(options.profile, run_options.simulation);
    run_options.map_id = "eval-" + world->name.substr(0, kMaxMapIdNameChars) + "-" + std::to_string(seed);
    auto run = SimulateEvalRun(*world, run_options);
    if (!run.ok()) return run.status();
    auto mapped = Map(*run, options, segmenters);
    if (!mapped.ok()) return mapped.status();

    SeedScore seed_score;
    seed_score.seed = seed;
    seed_score.keyframes = run->keyframe_order.size();
    seed_score.mapping_seconds = mapped->seconds;
    seed_score.score = ScorePlaces(JoinTruth(run->keyframe_order, run->true_rooms, mapped->map));
    const CategoryScore categories = ScoreCategories(seed_score.score, mapped->map.category_of, run->room_categories);
    seed_score.score.category_accuracy = categories.accuracy;
    seed_score.score.categories_judged = categories.judged;
    if (i == 0 && !options.png.empty()) {
      if (Status s = Render(*world, *run, mapped->map, seed_score.score, options); !s.ok()) return s;
    }
    scores.push_back(seed_score.score);
    evaluation.runs.push_back(std::move(seed_score));
  }
  evaluation.summary = Summarize(scores);
  return evaluation;
}

void WritePlaceEvaluation(const PlaceEvaluationOptions& options, const PlaceEvaluation& evaluation,
                          cli::JsonWriter& writer) {
  size_t keyframes = 0;
  double seconds = 0.0;
  for (const SeedScore& run : evaluation.runs) {
    keyframes += run.keyframes;
    seconds += run.mapping_seconds;
  }
  writer.Field("plan", evaluation.plan)
      .Field("robots", options.robots)
      .Field("repeat", options.repeat)
      .Field("seed", options.seed)
      .Field("ablate", std::string(AblationName(options.ablation)))
      .Field("profile", std::string(sim::SensorProfileName(options.profile)))
      .Field("via_daemon", options.via_daemon);
  WriteSummaryFields(evaluation.summary, writer);
  writer.Field("keyframes", static_cast<uint64_t>(keyframes))
      .Field("ms_per_keyframe", keyframes > 0 ? 1000.0 * seconds / static_cast<double>(keyframes) : 0.0);
  writer.Key("runs").BeginArray();
  for (const SeedScore& run : evaluation.runs) {
    writer.BeginObject().Field("seed", run.seed);
    WriteScoreFields(run.score, writer);
    writer.Field("keyframes", static_cast<uint64_t>(run.keyframes)).EndObject();
  }
  writer.EndArray();
}

}  // namespace placegraph::eval
