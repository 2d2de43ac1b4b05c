// The junction map a fleet builds, scored as the issue asks: simulated robots with realistic SLAM
// error publish into a real placegraphd, its junctions are read back and matched to the plan's true
// junctions (ScoreJunctionMap). placegraph-eval junctions and the junction-map test call it.
#ifndef PLACEGRAPH_CLIENT_EVAL_JUNCTION_MAP_EVALUATION_H_
#define PLACEGRAPH_CLIENT_EVAL_JUNCTION_MAP_EVALUATION_H_

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <ostream>

#include "client/cli/json_writer.h"
#include "client/client.h"
#include "client/eval/daemon_mapping.h"
#include "client/eval/eval_run.h"
#include "client/eval/junction_map_scorer.h"
#include "client/eval/true_junctions.h"
#include "client/sim/slam_error_model.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::eval {

// The SLAM error the junction-map target is stated with: drift 0.02 m per sqrt(m) driven and
// 3 cm jitter per keyframe (the simulator has no named profiles yet).
sim::SlamErrorOptions RealisticSlamError();

struct JunctionMapEvaluationOptions {
  RunOptions run;                      // the fleet (3 robots); its simulation.slam starts as RealisticSlamError()
  DaemonRunOptions daemon;             // the private placegraphd
  TrueJunctionOptions truth;           // how the plan's true junctions are read
  JunctionMapScorerOptions scorer;     // the 1.5 m match radius
  double visited_radius_m = 1.5;       // a true junction counts once a robot's true path came this close
  std::chrono::milliseconds settle{1000};  // junctions unchanged this long are final
  std::chrono::seconds settle_timeout{60};  // give up waiting for them to settle

  JunctionMapEvaluationOptions();
  // Names the broken rule: each part valid, visited radius > 0, settle times > 0.
  Status Validate() const;
};

// Reads the daemon's junctions of a map (the junctions query), as scorer points.
using JunctionReader = std::function<Result<std::vector<JunctionPoint>>(Client& client, const std::string& map_id)>;

// Why a true junction has no built junction matched to it, the first that holds in this order.
struct JunctionMissCauses {
  size_t unmatched_near = 0;   // a built junction lies within 2 x the match radius (placement, or taken by another)
  size_t not_admitted = 0;     // a candidate within the radius qualifies but its place is no corridor
  size_t low_support = 0;      // a candidate within the radius has N_min of its type but under min_support
  size_t below_n_min = 0;      // a candidate within the radius has fewer than N_min of its type
  size_t no_cluster = 0;       // junction readings within 2.5 m, but no candidate within the radius
  size_t read_as_none = 0;     // straight scans within 2.5 m, all read NONE
  size_t no_straight_scan = 0;  // no scan within 2.5 m passed the straight-motion gate
};

struct JunctionMapEvaluation {
  std::vector<JunctionPoint> built;  // the daemon's junctions, once settled
  std::vector<JunctionPoint> truth;  // the plan's true junctions a robot came near
  size_t truth_in_plan = 0;          // every true junction of the plan, visited or not
  size_t keyframes = 0;              // keyframes the fleet published
  size_t built_off_corridors = 0;    // built junctions that stand outside every corridor (in rooms, walls)
  JunctionMapScore score;            // built against truth
  std::optional<JunctionMissCauses> misses;  // in-process maps only (MapJunctionsInProcess)
};

// Simulates the fleet in `world`, maps it through a fresh placegraphd (MapThroughDaemon), reads the
// junctions with `read` until they stay unchanged for `settle`, and scores them against the true
// junctions a robot's true path came within visited_radius_m of. Errors: invalid options, the
// simulator's, the daemon run's, `read`'s, kTimeout when the junctions never settle.
Result<JunctionMapEvaluation> EvaluateJunctionMap(const sim::World& world, const JunctionMapEvaluationOptions& options,
                                                  const JunctionReader& read);

// Scores `evaluation.built` (already set, map frame) against the true junctions a robot's true path
// in `run` came near: fills truth, truth_in_plan, keyframes, built_off_corridors and score.
Status ScoreBuiltJunctions(const sim::World& world, const JunctionMapEvaluationOptions& options, const EvalRun& run,
                           JunctionMapEvaluation& evaluation);

// The figures as members of the caller's open JSON object: map_precision, map_recall,
// map_type_accuracy, map_typed_recall (true junctions found with the right type), map_built,
// map_true (visited), map_true_in_plan, map_matched, map_confusion (rows: true END, T, L, CROSS;
// columns: built END, T, L, CROSS), map_miss_causes when known.
void WriteJunctionMapFields(const JunctionMapEvaluation& evaluation, cli::JsonWriter& json);

// "map_miss_causes": {unmatched_near, not_admitted, ...} as a member of the open JSON object.
void WriteJunctionMissCauses(const JunctionMissCauses& misses, cli::JsonWriter& json);

// The same for a person: one line of figures and the confusion table.
void PrintJunctionMap(const JunctionMapEvaluation& evaluation, std::ostream& out);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_JUNCTION_MAP_EVALUATION_H_
