// `placegraph-eval all`: `places` on every floor plan of a folder, one table row per plan (means
// over the seeds) and the mean over plans.
//
// The last line is one JSON object:
//   {"floorplans": "../shared/data/floorplans", "robots": 3, "repeat": 5, "seed": 1, "ablate": "none",
//    "profile": "ideal",
//    "plans": [{"set": "tuning", "plan": "Freiburg52_scan", "tp": ..., "tp_std": ..., ..., "rr_std": ...,
//               "keyframes": ..., "ms_per_keyframe": ...}, ...],
//    "failed": [{"plan": ..., "error": ...}],
//    "tuning": {"plans": [...], "tp": ..., "tp_std": ..., ..., "min_precision": 0.71, "min_precision_plan": ...},
//    "validation": {...},   // as "tuning", over the validation plans (--split; plans in neither set)
//    "mean": {...}}         // as "tuning", over every plan; _std is the spread between plans
// With the default folder absent (../shared is not everywhere) it prints why and
// {"skipped": "..."}, exit 0; a folder given with --floorplans must exist.
#include <limits>
#include <optional>
#include <variant>

#include "client/cli/json_writer.h"
#include "client/eval/eval_commands.h"
#include "client/eval/place_evaluation.h"
#include "client/eval/run_flags.h"
#include "client/eval/score_table.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] = "usage: placegraph-eval all [--floorplans DIR] [flags]\n";

struct PlanOutcome {
  PlanFiles plan;
  Result<PlaceEvaluation> evaluation = Internal("not run");
};

// The mean over the plans of one set (or of every plan when `set` is empty) and its lowest
// precision: {"plans": [...], "tp": ..., ..., "min_precision": ..., "min_precision_plan": ...}.
void WriteSetMeans(const std::vector<PlanOutcome>& outcomes, const PlanSplit& split, std::optional<PlanSet> set,
                   cli::JsonWriter& json) {
  std::vector<ScoreSummary> summaries;
  double min_precision = std::numeric_limits<double>::infinity();
  std::string min_precision_plan;
  json.Key("plans").BeginArray();
  for (const PlanOutcome& o : outcomes) {
    if (!o.evaluation.ok() || (set && split.SetOf(o.evaluation->plan) != *set)) continue;
    json.String(o.evaluation->plan);
    summaries.push_back(o.evaluation->summary);
    if (o.evaluation->summary.precision.mean < min_precision) {
      min_precision = o.evaluation->summary.precision.mean;
      min_precision_plan = o.evaluation->plan;
    }
  }
  json.EndArray();
  WriteSummaryFields(SummarizeMeans(summaries), json);
  if (summaries.empty()) {
    json.Key("min_precision").Null().Field("min_precision_plan", "");
  } else {
    json.Field("min_precision", min_precision).Field("min_precision_plan", min_precision_plan);
  }
}

void WriteJson(const PlanFolder& folder, const PlaceEvaluationOptions& options,
               const std::vector<PlanOutcome>& outcomes, std::ostream& out) {
  cli::JsonWriter json;
  json.BeginObject()
      .Field("floorplans", folder.dir.string())
      .Field("robots", options.robots)
      .Field("repeat", options.repeat)
      .Field("seed", options.seed)
      .Field("ablate", std::string(AblationName(options.ablation)))
      .Field("profile", std::string(sim::SensorProfileName(options.profile)));
  json.Key("plans").BeginArray();
  for (const PlanOutcome& o : outcomes) {
    if (!o.evaluation.ok()) continue;
    PlaceEvaluationOptions plan_options = options;
    plan_options.plan = o.plan;
    json.BeginObject().Field("set", std::string(PlanSetName(folder.split.SetOf(o.evaluation->plan))));
    WritePlaceEvaluation(plan_options, *o.evaluation, json);
    json.EndObject();
  }
  json.EndArray().Key("failed").BeginArray();
  for (const PlanOutcome& o : outcomes) {
    if (o.evaluation.ok()) continue;
    json.BeginObject()
        .Field("plan", o.plan.floorplan.stem().string())
        .Field("error", o.evaluation.status().ToString())
        .EndObject();
  }
  json.EndArray();
  for (PlanSet set : {PlanSet::kTuning, PlanSet::kValidation}) {
    json.Key(std::string(PlanSetName(set))).BeginObject();
    WriteSetMeans(outcomes, folder.split, set, json);
    json.EndObject();
  }
  json.Key("mean").BeginObject();
  WriteSetMeans(outcomes, folder.split, std::nullopt, json);
  json.EndObject();
  out << json.EndObject().str() << "\n";
}

}  // namespace

int RunAllCommand(const std::vector<std::string>& args, const SegmenterFactory& segmenters, std::ostream& out,
                  std::ostream& err) {
  options::Flags flags;
  DefineFolderFlags(flags);
  flags.DefineString("png-dir", "", "DIR", "draw each plan's first run as DIR/<plan>.png");
  DefinePlanFlags(flags, /*with_files=*/false);
  DefineRunFlags(flags);
  DefineOutputFlags(flags);
  PlaceEvaluationOptions options;
  const auto read = [&]() -> Status {
    auto plan = ReadPlanFlags(flags, /*with_files=*/false);
    if (!plan.ok()) return plan.status();
    options.plan = *plan;
    ReadRunFlags(flags, options);
    return Status::Ok();
  };
  if (auto exit_code = ParseCommandLine(flags, args, "all", kUsage, read, out, err)) return *exit_code;
  auto opened = OpenPlanFolder(flags, options.plan.resolution, "all", out, err);
  if (const int* exit_code = std::get_if<int>(&opened)) return *exit_code;
  const PlanFolder& folder = std::get<PlanFolder>(opened);
  const std::filesystem::path& dir = folder.dir;
  const std::vector<PlanFiles>& plans = folder.plans;

  std::vector<PlanOutcome> outcomes;
  for (const PlanFiles& plan : plans) {
    PlaceEvaluationOptions plan_options = options;
    plan_options.plan = plan;
    if (!flags.GetString("png-dir").empty()) {
      plan_options.png = std::filesystem::path(flags.GetString("png-dir")) / plan.floorplan.filename();
    }
    outcomes.push_back({plan, EvaluatePlaces(plan_options, segmenters)});
    if (!outcomes.back().evaluation.ok()) {
      err << "placegraph-eval all: " << plan.floorplan.string() << ": " << outcomes.back().evaluation.status().ToString()
          << "\n";
    }
  }
  bool failed = false;
  if (!flags.GetBool("json")) {
    out << dir.string() << ": " << plans.size() << " plans, " << options.robots << " robots, " << options.repeat
        << " run(s) each from seed " << options.seed << ", ablate " << AblationName(options.ablation) << ", profile "
        << sim::SensorProfileName(options.profile) << "\n";
    // Tuning plans first, then validation plans, each set with its own mean row.
    ScoreTable table("PLAN");
    std::vector<ScoreSummary> summaries;
    for (PlanSet set : {PlanSet::kTuning, PlanSet::kValidation}) {
      std::vector<ScoreSummary> in_set;
      for (const PlanOutcome& o : outcomes) {
        if (!o.evaluation.ok() || folder.split.SetOf(o.evaluation->plan) != set) continue;
        table.AddRow(o.evaluation->plan, o.evaluation->summary);
        in_set.push_back(o.evaluation->summary);
        summaries.push_back(o.evaluation->summary);
      }
      table.AddRow("mean " + std::string(PlanSetName(set)) + " (" + std::to_string(in_set.size()) + ")",
                   SummarizeMeans(in_set));
    }
    table.AddRow("mean (all " + std::to_string(summaries.size()) + ")", SummarizeMeans(summaries));
    table.Print(out);
  }
  for (const PlanOutcome& o : outcomes) failed = failed || !o.evaluation.ok();
  WriteJson(folder, options, outcomes, out);
  return failed ? kExitFailed : kExitOk;
}

}  // namespace placegraph::eval
