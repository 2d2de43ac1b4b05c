// One plan's place-segmentation evaluation over K seeds: simulate, map (in-process or through a
// real placegraphd), score against the ground truth. The places and all commands call it.
#ifndef PLACEGRAPH_CLIENT_EVAL_PLACE_EVALUATION_H_
#define PLACEGRAPH_CLIENT_EVAL_PLACE_EVALUATION_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "client/eval/daemon_mapping.h"
#include "client/eval/eval_run.h"
#include "client/eval/place_scorer.h"
#include "client/eval/score_summary.h"
#include "client/eval/segmenter_factory.h"
#include "client/sim/sensor_profile.h"
#include "service/core/status.h"

namespace placegraph::eval {

struct PlaceEvaluationOptions {
  PlanFiles plan;                   // the floor plan and its ground truth
  int robots = 3;                   // robots per run
  uint64_t seed = 1;                // the first run's seed; run i uses seed + i
  int repeat = 1;                   // runs (seeds) to average over
  mapping::st360::Ablation ablation = mapping::st360::Ablation::kNone;  // the segmenter part switched off
  sim::SensorProfile profile = sim::SensorProfile::kIdeal;  // the robots' SLAM and sensor errors (--profile)
  std::filesystem::path png;        // draw the first run's map here; empty: no drawing
  bool via_daemon = false;          // map through a real placegraphd instead of in-process
  DaemonRunOptions daemon;          // used when via_daemon; its ablation is set from `ablation`
  // Names the broken rule: robots in [1, 64], repeat in [1, 1000], both plan files given, and
  // the daemon options when via_daemon.
  Status Validate() const;
};

struct SeedScore {
  uint64_t seed = 0;
  PlaceScore score;
  size_t keyframes = 0;          // keyframes the fleet published
  double mapping_seconds = 0.0;  // wall time of the mapping (and, via the daemon, of DDS too)
};

struct PlaceEvaluation {
  std::string plan;  // the world's name (the floor plan's stem)
  std::vector<SeedScore> runs;
  ScoreSummary summary;
};

// Errors: invalid options, loading the plan, the simulator's, the segmenter factory's, the
// daemon run's, kFailedPrecondition when the daemon placed no keyframe (no segmenter running),
// the renderer's.
Result<PlaceEvaluation> EvaluatePlaces(const PlaceEvaluationOptions& options, const SegmenterFactory& segmenters);

// The members of one evaluation into the open object: plan, robots, repeat, seed, ablate, profile,
// via_daemon, the summary (tp, tp_std, ... rr, rr_std), keyframes, ms_per_keyframe, runs[].
void WritePlaceEvaluation(const PlaceEvaluationOptions& options, const PlaceEvaluation& evaluation,
                          cli::JsonWriter& writer);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_PLACE_EVALUATION_H_
