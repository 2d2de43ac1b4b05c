// `placegraph-eval localize --floorplan F.png`: issue 20's localization evaluation. 3 simulated
// robots (realistic profile) map the plan through a real placegraphd; then --sequences fresh
// sequences (1-4 edges of the plan's true corridor graph, half started inside an edge) are
// observed as a robot would (the junction classifier at the nodes, SLAM lengths and turns, objects
// with 30 % missed and 10 % spurious) and localized on the daemon's junction layer with the
// localizer the daemon uses, and on the true graph (the oracle, unless --no-oracle).
//
// The last line is one JSON object:
//   {"seed": 1, "profile": "realistic", "plan": "office_a", "sequences": 200, "top1": 0.95,
//    "top3": 0.99, "median_margin": 0.2, "top1_with_counterpart": ..., "unmatched_node": 3,
//    "no_map_edge": 1, "errors": 0, "oracle": {...the same figures...}, "map_precision": ...,
//    "map_edges": ..., "map_objects": ..., "sensed": {...}}
// With --all-plans: {"seed", "profile", "plans": [{plan, set, ...}], "tuning": {figures pooled},
// "validation": {...}, "overall": {...}}.
#include <iomanip>
#include <iostream>
#include <variant>

#include "client/cli/json_writer.h"
#include "client/eval/eval_commands.h"
#include "client/eval/fleet_layer.h"
#include "client/eval/localization_evaluation.h"
#include "client/eval/localization_report.h"
#include "client/eval/path_localizer_factory.h"
#include "client/eval/run_flags.h"
#include "client/sim/sensor_profile.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] =
    "usage: placegraph-eval localize --floorplan F.png [--sequences N] [--seed S] [--profile P] [flags]\n"
    "       placegraph-eval localize --generated [--seed S] [flags]\n"
    "       placegraph-eval localize --all-plans [--floorplans DIR] [--split FILE] [flags]\n";

void DefineFlags(options::Flags& flags) {
  DefinePlanFlags(flags, /*with_files=*/true);
  DefineFolderFlags(flags);
  flags.DefineBool("generated", "a small generated building (48 m x 36 m, every junction type) of --seed, no plan file");
  flags.DefineBool("all-plans", "every plan of --floorplans, pooled per set (tuning, validation) and overall");
  flags.DefineChoice("profile", "realistic", sim::SensorProfileNames(), "the robots' SLAM and sensor errors");
  DefineOutputFlags(flags);
  flags.DefineInt("seed", 1, 0, INT64_MAX, "S", "the fleet's run and the sequences");
  flags.DefineInt("sequences", 200, 1, 1000000, "N", "sequences localized per plan");
  flags.DefineInt("robots", 3, 1, 64, "N", "robots mapping the plan through placegraphd");
  flags.DefineInt("domain", 77, 0, 232, "N", "DDS domain of the private placegraphd");
  flags.DefineInt("object-miss-percent", 30, 0, 100, "P", "objects along a segment not reported (issue 20: 30)");
  flags.DefineInt("false-positive-percent", 10, 0, 1000, "P", "spurious objects per 100 placed (issue 20: 10)");
  flags.DefineInt("start-inside-percent", 50, 0, 100, "P", "sequences started inside an edge (Eq. 1)");
  flags.DefineBool("true-node-types", "ablation: robots report each node's true type, not the classifier's");
  flags.DefineBool("trace", "one line per sequence on the true graph: its report, its truth, the top 3");
  flags.DefineBool("no-oracle", "do not also localize on the plan's true corridor graph");
}

bool WithPlanFile(const options::Flags& flags) { return !flags.GetBool("all-plans") && !flags.GetBool("generated"); }

Status ReadOptions(const options::Flags& flags, LocalizationEvaluationOptions& options) {
  auto plan = ReadPlanFlags(flags, WithPlanFile(flags));
  if (!plan.ok()) return plan.status();
  options.map.run.seed = static_cast<uint64_t>(flags.GetInt("seed"));
  options.map.run.robots = static_cast<int>(flags.GetInt("robots"));
  options.map.daemon.domain = static_cast<int>(flags.GetInt("domain"));
  sim::ApplySensorProfile(*sim::ParseSensorProfile(flags.GetString("profile")), options.map.run.simulation);
  options.sequences = static_cast<int>(flags.GetInt("sequences"));
  options.observation.object_miss_probability = static_cast<double>(flags.GetInt("object-miss-percent")) / 100.0;
  options.observation.false_positive_rate = static_cast<double>(flags.GetInt("false-positive-percent")) / 100.0;
  options.walks.start_inside_probability = static_cast<double>(flags.GetInt("start-inside-percent")) / 100.0;
  options.oracle = !flags.GetBool("no-oracle");
  options.observation.true_node_types = flags.GetBool("true-node-types");
  if (flags.GetBool("trace")) options.trace = &std::cerr;
  return options.Validate();
}

Result<LocalizationEvaluation> Evaluate(const Result<sim::World>& world, const LocalizationEvaluationOptions& options) {
  if (!world.ok()) return world.status();
  return EvaluateLocalization(*world, options, PathLocalizerFactory());
}

Result<LocalizationEvaluation> EvaluatePlan(const PlanFiles& plan, const LocalizationEvaluationOptions& options) {
  return Evaluate(LoadPlanWorld(plan, options.map.run.seed), options);
}

Result<LocalizationEvaluation> EvaluateGenerated(const LocalizationEvaluationOptions& options) {
  return Evaluate(SmallGeneratedBuilding(options.map.run.seed), options);
}

void WritePooled(const char* name, const LocalizationFigures& figures, size_t plans, cli::JsonWriter& json) {
  json.Key(name).BeginObject();
  json.Field("plans", static_cast<uint64_t>(plans));
  WriteLocalizationFigures(figures, json);
  json.EndObject();
}

int RunAllPlans(const options::Flags& flags, const LocalizationEvaluationOptions& options, std::ostream& out,
                std::ostream& err) {
  auto opened = OpenPlanFolder(flags, 0.05, "localize", out, err);
  if (const int* exit_code = std::get_if<int>(&opened)) return *exit_code;
  const PlanFolder& folder = std::get<PlanFolder>(opened);
  const bool json_only = flags.GetBool("json");
  cli::JsonWriter json;
  json.BeginObject();
  json.Field("seed", options.map.run.seed).Field("profile", flags.GetString("profile"));
  json.Key("plans").BeginArray();
  LocalizationFigures tuning, validation, overall, oracle;
  size_t tuning_plans = 0, validation_plans = 0;
  for (const PlanFiles& plan : folder.plans) {
    auto evaluation = EvaluatePlan(plan, options);
    if (!evaluation.ok()) {
      err << "placegraph-eval localize: " << plan.floorplan.string() << ": " << evaluation.status().ToString() << "\n";
      return kExitFailed;
    }
    const PlanSet set = folder.split.SetOf(evaluation->plan);
    if (!json_only) {
      out << "(" << PlanSetName(set) << ") ";
      PrintLocalizationEvaluation(*evaluation, out);
    }
    json.BeginObject();
    json.Field("set", std::string(PlanSetName(set)));
    WriteLocalizationEvaluation(*evaluation, json);
    json.EndObject();
    Add(set == PlanSet::kTuning ? tuning : validation, evaluation->on_map);
    ++(set == PlanSet::kTuning ? tuning_plans : validation_plans);
    Add(overall, evaluation->on_map);
    Add(oracle, evaluation->on_truth);
  }
  json.EndArray();
  WritePooled("tuning", tuning, tuning_plans, json);
  WritePooled("validation", validation, validation_plans, json);
  WritePooled("overall", overall, tuning_plans + validation_plans, json);
  if (options.oracle) WritePooled("oracle_overall", oracle, tuning_plans + validation_plans, json);
  json.EndObject();
  if (!json_only) {
    out << "tuning plans: " << FiguresLine(tuning) << "\nvalidation plans: " << FiguresLine(validation)
        << "\noverall: " << FiguresLine(overall) << "\n";
    if (options.oracle) out << "overall on the true graphs (oracle): " << FiguresLine(oracle) << "\n";
  }
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace

int RunLocalizeCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  options::Flags flags;
  DefineFlags(flags);
  LocalizationEvaluationOptions options;
  PlanFiles plan;
  const auto read = [&]() -> Status {
    if (Status s = ReadOptions(flags, options); !s.ok()) return s;
    if (WithPlanFile(flags)) plan = *ReadPlanFlags(flags, true);
    return Status::Ok();
  };
  if (auto exit_code = ParseCommandLine(flags, args, "localize", kUsage, read, out, err)) return *exit_code;
  if (flags.GetBool("all-plans")) return RunAllPlans(flags, options, out, err);
  auto evaluation = flags.GetBool("generated") ? EvaluateGenerated(options) : EvaluatePlan(plan, options);
  if (!evaluation.ok()) {
    err << "placegraph-eval localize: " << evaluation.status().ToString() << "\n";
    return kExitFailed;
  }
  if (!flags.GetBool("json")) PrintLocalizationEvaluation(*evaluation, out);
  cli::JsonWriter json;
  json.BeginObject();
  json.Field("seed", options.map.run.seed).Field("profile", flags.GetString("profile"));
  WriteLocalizationEvaluation(*evaluation, json);
  json.EndObject();
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace placegraph::eval
