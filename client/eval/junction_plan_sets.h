// placegraph-eval junctions over a folder of plans: each plan's classifier (and junction-map)
// figures with its set, and per set (tuning, validation) the mean over plans and the pooled
// confusion. The shipped model is trained on scans of the tuning plans, so validation is the
// honest figure.
#ifndef PLACEGRAPH_CLIENT_EVAL_JUNCTION_PLAN_SETS_H_
#define PLACEGRAPH_CLIENT_EVAL_JUNCTION_PLAN_SETS_H_

#include <optional>
#include <ostream>
#include <vector>

#include "client/cli/json_writer.h"
#include "client/eval/junction_evaluation.h"
#include "client/eval/junction_map_evaluation.h"
#include "client/eval/plan_split.h"

namespace placegraph::eval {

struct PlanJunctionOutcome {
  PlanSet set = PlanSet::kValidation;
  JunctionFigures figures;
  std::optional<JunctionMapEvaluation> map;  // unless --no-map
};

// One line a plan, then per set: mean accuracy, accuracy without NONE, URG accuracy and (when
// mapped) map precision, recall, type accuracy and typed recall, and the pooled confusion.
void PrintPlanSets(const std::vector<PlanJunctionOutcome>& outcomes, std::ostream& out);

// Members of the open JSON object: "plans": [{plan, set, accuracy, accuracy_without_none,
// by_scanner, map_* ...}], and "tuning" / "validation": {plans, accuracy, accuracy_without_none,
// urg_accuracy, map_precision, map_recall, map_type_accuracy, map_typed_recall (means over plans),
// confusion (pooled)}.
void WritePlanSets(const std::vector<PlanJunctionOutcome>& outcomes, cli::JsonWriter& json);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_JUNCTION_PLAN_SETS_H_
