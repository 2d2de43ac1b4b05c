// `placegraph-eval routes --floorplan F.png`: issue 21's localizable-routes target. Start/goal
// pairs of a plan's true junctions are routed by `--cost length` and `--cost localizable` (the
// daemon's search and edge costs), each route driven with the realistic profile's sensors and
// localized after every edge (top-1 of the localize query over the last --window edges), on the
// plan's true graph (the oracle) and on the junction layer 3 robots built through a real placegraphd.
//
// The last line is one JSON object:
//   {"seed", "profile", "kappa", "window_edges", "plan", "graph_nodes", "graph_edges",
//    "oracle": {"pairs", "no_route", "no_counterpart", "differing", "length": {"routes", "queries",
//    "localized", "localized_fraction", "length_m"}, "localizable": {...}, "length_overhead",
//    "per_route_gain": {"mean", "standard_error", "routes"}},
//    "map_junctions", "map_edges", "map_precision", "map_recall", "fleet_map": {...as oracle}}
// With --all-plans: {"seed", ..., "plans": [{plan, set, ...}], "tuning": {"plans", "oracle",
// "fleet_map"}, "validation": {...}, "overall": {...}}.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <variant>

#include "client/cli/json_writer.h"
#include "client/eval/eval_commands.h"
#include "client/eval/fleet_layer.h"
#include "client/eval/route_localization.h"
#include "client/eval/route_localization_report.h"
#include "client/eval/run_flags.h"
#include "client/sim/sensor_profile.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] =
    "usage: placegraph-eval routes --floorplan F.png [--pairs N] [--seed S] [--kappa K] [--window N] [flags]\n"
    "       placegraph-eval routes --generated [--seed S] [flags]\n"
    "       placegraph-eval routes --all-plans [--floorplans DIR] [--split FILE] [flags]\n";

void DefineFlags(options::Flags& flags) {
  DefinePlanFlags(flags, /*with_files=*/true);
  DefineFolderFlags(flags);
  flags.DefineBool("generated", "a small generated building (48 m x 36 m, every junction type) of --seed, no plan file");
  flags.DefineBool("all-plans", "every plan of --floorplans, pooled per set (tuning, validation) and overall");
  flags.DefineChoice("profile", "realistic", sim::SensorProfileNames(), "the robots' SLAM and sensor errors");
  DefineOutputFlags(flags);
  flags.DefineInt("seed", 1, 0, INT64_MAX, "S", "the fleet's run, the pairs and the drives");
  flags.DefineInt("pairs", 40, 1, 100000, "N", "start/goal pairs routed per plan");
  flags.DefineInt("window", 4, 1, 16, "N", "edges the localize query after each edge reports (the last N)");
  flags.DefineString("kappa", "1", "K", "κ of --cost localizable: an edge W cannot tell apart costs (1 + κ) x its length");
  flags.DefineInt("robots", 3, 1, 64, "N", "robots mapping the plan through placegraphd");
  flags.DefineInt("domain", 77, 0, 232, "N", "DDS domain of the private placegraphd");
  flags.DefineInt("object-miss-percent", 30, 0, 100, "P", "objects along a segment not reported (issue 20: 30)");
  flags.DefineInt("false-positive-percent", 10, 0, 1000, "P", "spurious objects per 100 placed (issue 20: 10)");
  flags.DefineBool("no-fleet-map", "route on the true graph only (no placegraphd, no fleet)");
}

bool WithPlanFile(const options::Flags& flags) { return !flags.GetBool("all-plans") && !flags.GetBool("generated"); }

Status ReadOptions(const options::Flags& flags, RouteLocalizationOptions& options) {
  auto plan = ReadPlanFlags(flags, WithPlanFile(flags));
  if (!plan.ok()) return plan.status();
  LocalizationEvaluationOptions& loc = options.localization;
  loc.map.run.seed = static_cast<uint64_t>(flags.GetInt("seed"));
  loc.map.run.robots = static_cast<int>(flags.GetInt("robots"));
  loc.map.daemon.domain = static_cast<int>(flags.GetInt("domain"));
  sim::ApplySensorProfile(*sim::ParseSensorProfile(flags.GetString("profile")), loc.map.run.simulation);
  loc.observation.object_miss_probability = static_cast<double>(flags.GetInt("object-miss-percent")) / 100.0;
  loc.observation.false_positive_rate = static_cast<double>(flags.GetInt("false-positive-percent")) / 100.0;
  options.pairs = static_cast<int>(flags.GetInt("pairs"));
  options.window_edges = static_cast<int>(flags.GetInt("window"));
  const std::string& kappa = flags.GetString("kappa");
  char* end = nullptr;
  options.kappa = std::strtod(kappa.c_str(), &end);
  if (kappa.empty() || *end != '\0' || !std::isfinite(options.kappa)) {
    return InvalidArgument("--kappa: '" + kappa + "' is not a number");
  }
  options.fleet_map = !flags.GetBool("no-fleet-map");
  return options.Validate();
}

void WriteHeader(const options::Flags& flags, const RouteLocalizationOptions& options, cli::JsonWriter& json) {
  json.Field("seed", options.localization.map.run.seed).Field("profile", flags.GetString("profile"));
  json.Field("kappa", options.kappa).Field("window_edges", options.window_edges);
}

struct Pooled {
  RouteFigures oracle, fleet_map;
  size_t plans = 0;
  void Add(const RouteLocalizationEvaluation& e) {
    eval::Add(oracle, e.oracle);
    eval::Add(fleet_map, e.fleet_map);
    ++plans;
  }
  void Write(const char* name, bool with_map, cli::JsonWriter& json) const {
    json.Key(name).BeginObject();
    json.Field("plans", static_cast<uint64_t>(plans));
    WriteRouteFigures("oracle", oracle, json);
    if (with_map) WriteRouteFigures("fleet_map", fleet_map, json);
    json.EndObject();
  }
  void Print(const char* name, bool with_map, std::ostream& out) const {
    out << name << " (" << plans << " plans), true graphs: " << RouteFiguresLine(oracle) << "\n";
    if (with_map) out << name << ", fleet's maps: " << RouteFiguresLine(fleet_map) << "\n";
  }
};

int RunAllPlans(const options::Flags& flags, const RouteLocalizationOptions& options, std::ostream& out,
                std::ostream& err) {
  auto opened = OpenPlanFolder(flags, 0.05, "routes", out, err);
  if (const int* exit_code = std::get_if<int>(&opened)) return *exit_code;
  const PlanFolder& folder = std::get<PlanFolder>(opened);
  const bool json_only = flags.GetBool("json");
  cli::JsonWriter json;
  json.BeginObject();
  WriteHeader(flags, options, json);
  json.Key("plans").BeginArray();
  Pooled tuning, validation, overall;
  for (const PlanFiles& plan : folder.plans) {
    auto world = LoadPlanWorld(plan, options.localization.map.run.seed);
    auto evaluation = world.ok() ? EvaluateRouteLocalization(*world, options)
                                 : Result<RouteLocalizationEvaluation>(world.status());
    if (!evaluation.ok()) {
      err << "placegraph-eval routes: " << plan.floorplan.string() << ": " << evaluation.status().ToString() << "\n";
      return kExitFailed;
    }
    const PlanSet set = folder.split.SetOf(evaluation->plan);
    if (!json_only) {
      out << "(" << PlanSetName(set) << ") ";
      PrintRouteLocalization(*evaluation, options.fleet_map, out);
    }
    json.BeginObject();
    json.Field("set", std::string(PlanSetName(set)));
    WriteRouteLocalization(*evaluation, options.fleet_map, json);
    json.EndObject();
    (set == PlanSet::kTuning ? tuning : validation).Add(*evaluation);
    overall.Add(*evaluation);
  }
  json.EndArray();
  tuning.Write("tuning", options.fleet_map, json);
  validation.Write("validation", options.fleet_map, json);
  overall.Write("overall", options.fleet_map, json);
  json.EndObject();
  if (!json_only) {
    tuning.Print("tuning plans", options.fleet_map, out);
    validation.Print("validation plans", options.fleet_map, out);
    overall.Print("overall", options.fleet_map, out);
  }
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace

int RunRoutesCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  options::Flags flags;
  DefineFlags(flags);
  RouteLocalizationOptions options;
  PlanFiles plan;
  const auto read = [&]() -> Status {
    if (Status s = ReadOptions(flags, options); !s.ok()) return s;
    if (WithPlanFile(flags)) plan = *ReadPlanFlags(flags, true);
    return Status::Ok();
  };
  if (auto exit_code = ParseCommandLine(flags, args, "routes", kUsage, read, out, err)) return *exit_code;
  if (flags.GetBool("all-plans")) return RunAllPlans(flags, options, out, err);
  const uint64_t seed = options.localization.map.run.seed;
  auto world = flags.GetBool("generated") ? SmallGeneratedBuilding(seed) : LoadPlanWorld(plan, seed);
  auto evaluation = world.ok() ? EvaluateRouteLocalization(*world, options)
                               : Result<RouteLocalizationEvaluation>(world.status());
  if (!evaluation.ok()) {
    err << "placegraph-eval routes: " << evaluation.status().ToString() << "\n";
    return kExitFailed;
  }
  if (!flags.GetBool("json")) PrintRouteLocalization(*evaluation, options.fleet_map, out);
  cli::JsonWriter json;
  json.BeginObject();
  WriteHeader(flags, options, json);
  WriteRouteLocalization(*evaluation, options.fleet_map, json);
  json.EndObject();
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace placegraph::eval
