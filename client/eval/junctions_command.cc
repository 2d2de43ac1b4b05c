// `placegraph-eval junctions --floorplan F.png`: the shipped junction classifier on simulated
// scans of one floor plan (robots driving into its junctions; true types from JunctionTruth).
// The model is trained on generated buildings only, so every real plan is one it never saw.
//
// The last line is one JSON object:
//   {"plan": "office_a", "seed": 1, "scanner": "all", "scans": 3000, "skipped": 0,
//    "accuracy": 0.93, "accuracy_without_none": 0.97,
//    "confusion": {"NONE": {"NONE": 2100, "END": 3, ...}, ...},
//    "by_scanner": {"sick-180": {"accuracy": ..., "accuracy_without_none": ..., "scans": ...}, ...}}
// Unless --no-map, 3 simulated robots with realistic SLAM error also map the plan through a real
// placegraphd and its junctions are scored against the plan's true junctions (within 1.5 m):
// "map_precision", "map_recall", "map_type_accuracy" and the rest of WriteJunctionMapFields.
// With --sweep-bins it also holds "sweep": [{"bins": 10, "feature": "analog", "accuracy": ...,
// "accuracy_without_none": ..., "support_vectors": ...}, ...] (the paper's Fig. 7a and 7b).
#include <iomanip>
#include <optional>
#include <variant>

#include "client/cli/json_writer.h"
#include "client/eval/eval_commands.h"
#include "client/eval/junction_bin_sweep.h"
#include "client/eval/junction_evaluation.h"
#include "client/eval/daemon_junction_reader.h"
#include "client/eval/junction_map_evaluation.h"
#include "client/eval/junction_map_in_process.h"
#include "client/eval/junction_plan_sets.h"
#include "client/eval/run_flags.h"
#include "client/sim/sensor_profile.h"
#include "client/train/junction_training.h"
#include "service/mapping/junction_layer/junction_layer_options.h"
#include "service/options/option_table.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] =
    "usage: placegraph-eval junctions --floorplan F.png [--seed S] [--scanner NAME] [flags]\n"
    "       placegraph-eval junctions --all-plans [--floorplans DIR] [--split FILE] [flags]\n";

void DefineFlags(options::Flags& flags) {
  DefinePlanFlags(flags, /*with_files=*/true);
  DefineFolderFlags(flags);
  flags.DefineBool("all-plans", "every plan of --floorplans, with per-set (tuning, validation) means");
  flags.DefineChoice("profile", "realistic", sim::SensorProfileNames(), "the mapping robots' SLAM and sensor errors");
  DefineOutputFlags(flags);
  flags.DefineInt("seed", 1, 0, INT64_MAX, "S", "poses, noise and clutter");
  flags.DefineInt("scans", 3000, 1, 10000000, "N", "simulated scans over the plan");
  flags.DefineChoice("scanner", "all", {"all", "sick-180", "urg-270", "lidar-360"},
                     "scanner model (all: the three in turn)");
  flags.DefineString("model", "", "FILE", "SVM model (default: the shipped data/junction_model.yml.gz)");
  flags.DefineInt("robots", 3, 1, 64, "N", "robots mapping the plan through placegraphd (the junction map)");
  flags.DefineInt("domain", 77, 0, 232, "N", "DDS domain of the private placegraphd (the junction map)");
  flags.DefineBool("no-map", "score the classifier only: no junction map through placegraphd");
  flags.DefineBool("in-process", "map in-process as placegraphd's mapping worker does (no DDS), and say why "
                   "each missed true junction is missing (map_miss_causes); the junction layer's keys as flags");
  options::DefineFlags(mapping::junction_layer::JunctionLayerOptionTable(),
                       mapping::junction_layer::JunctionLayerOptions{}, flags);
  flags.DefineString("failures-png", "", "DIR", "draw each misclassified scan (plan, returns, signature) into DIR");
  flags.DefineBool("sweep-bins", "also train SVMs for N_b = 10..100, analog and binary (Fig. 7a)");
}

Status ReadOptions(const options::Flags& flags, JunctionEvaluationOptions& options) {
  auto plan = ReadPlanFlags(flags, /*with_files=*/!flags.GetBool("all-plans"));
  if (!plan.ok()) return plan.status();
  options.plan = *plan;
  options.seed = static_cast<uint64_t>(flags.GetInt("seed"));
  options.scans = static_cast<int>(flags.GetInt("scans"));
  options.scanner = flags.GetString("scanner");
  if (!flags.GetString("model").empty()) options.model = flags.GetString("model");
  options.failures_png = flags.GetString("failures-png");
  return options.Validate();
}

void PrintFigures(const JunctionFigures& figures, const JunctionEvaluationOptions& options, std::ostream& out) {
  out << figures.plan << ": " << figures.scans << " simulated scans (seed " << options.seed << ", scanner "
      << options.scanner << "), " << figures.skipped << " refused\n";
  out << "accuracy " << std::fixed << std::setprecision(4) << figures.confusion.Accuracy() << ", without NONE "
      << figures.confusion.AccuracyWithoutNone() << std::defaultfloat << "\n";
  figures.confusion.PrintTable(out);
  for (const auto& [name, confusion] : figures.by_scanner) {
    out << "  " << name << ": accuracy " << std::fixed << std::setprecision(4) << confusion.Accuracy()
        << ", without NONE " << confusion.AccuracyWithoutNone() << std::defaultfloat << " (" << confusion.total()
        << " scans)\n";
  }
}

// The junction map 3 robots make of the plan through a real placegraphd, scored against its truth.
Result<JunctionMapEvaluation> MapJunctions(const options::Flags& flags, const JunctionEvaluationOptions& options) {
  Result<sim::World> world = LoadPlanWorld(options.plan, options.seed);
  if (!world.ok()) return world.status();
  JunctionMapEvaluationOptions map;
  map.run.seed = options.seed;
  map.run.robots = static_cast<int>(flags.GetInt("robots"));
  map.daemon.domain = static_cast<int>(flags.GetInt("domain"));
  sim::ApplySensorProfile(*sim::ParseSensorProfile(flags.GetString("profile")), map.run.simulation);
  if (flags.GetBool("in-process")) {
    mapping::junction_layer::JunctionLayerOptions layer;
    if (Status s = options::ApplyFlags(mapping::junction_layer::JunctionLayerOptionTable(), flags, layer); !s.ok()) {
      return s;
    }
    if (Status s = layer.Validate(); !s.ok()) return s;
    return MapJunctionsInProcess(*world, map, layer, options.model);
  }
  return EvaluateJunctionMap(*world, map, ReadDaemonJunctions);
}

// Fig. 7a on this plan: SVMs with the paper's C = 5, γ = 1 trained on the shipped training set.
Result<std::vector<BinSweepPoint>> Sweep(const JunctionEvaluationOptions& options) {
  Result<sim::World> world = LoadPlanWorld(options.plan, options.seed);
  if (!world.ok()) return world.status();
  Result<std::vector<sim::LabelledScan>> test =
      SimulatePlanJunctionScans(*world, options, *ScannerModelsNamed(options.scanner));
  if (!test.ok()) return test.status();
  Result<std::vector<sim::LabelledScan>> training = sim::GenerateJunctionScanSet(train::JunctionTrainingOptions{}.scans);
  if (!training.ok()) return training.status();
  return SweepSignatureBins(*training, *test, {10, 20, 30, 40, 50, 60, 70, 80, 90, 100},
                            mapping::junctions::SvmParameters{});
}

const char* FeatureName(mapping::junctions::SignatureFeature f) {
  return f == mapping::junctions::SignatureFeature::kAnalog ? "analog" : "binary";
}

// --all-plans: every plan of the folder, per-set means.
int RunAllPlans(const options::Flags& flags, JunctionEvaluationOptions options, std::ostream& out, std::ostream& err) {
  auto opened = OpenPlanFolder(flags, options.plan.resolution, "junctions", out, err);
  if (const int* exit_code = std::get_if<int>(&opened)) return *exit_code;
  const PlanFolder& folder = std::get<PlanFolder>(opened);
  const bool json_only = flags.GetBool("json");
  std::vector<PlanJunctionOutcome> outcomes;
  for (const PlanFiles& plan : folder.plans) {
    options.plan = plan;
    Result<JunctionFigures> figures = EvaluateJunctions(options);
    if (!figures.ok()) {
      err << "placegraph-eval junctions: " << plan.floorplan.string() << ": " << figures.status().ToString() << "\n";
      return kExitFailed;
    }
    PlanJunctionOutcome outcome;
    outcome.set = folder.split.SetOf(figures->plan);
    outcome.figures = std::move(figures).value();
    if (!flags.GetBool("no-map")) {
      auto mapped = MapJunctions(flags, options);
      if (!mapped.ok()) {
        err << "placegraph-eval junctions: " << outcome.figures.plan << ": junction map: " << mapped.status().ToString()
            << "\n";
        return kExitFailed;
      }
      outcome.map = std::move(mapped).value();
    }
    if (!json_only) {
      out << outcome.figures.plan << " (" << PlanSetName(outcome.set) << "): accuracy " << std::fixed
          << std::setprecision(4) << outcome.figures.confusion.Accuracy() << std::defaultfloat << "\n";
    }
    outcomes.push_back(std::move(outcome));
  }
  if (!json_only) PrintPlanSets(outcomes, out);
  cli::JsonWriter json;
  json.BeginObject();
  json.Field("seed", options.seed);
  json.Field("scanner", options.scanner);
  json.Field("scans", options.scans);
  json.Field("profile", flags.GetBool("no-map") ? std::string("none") : flags.GetString("profile"));
  WritePlanSets(outcomes, json);
  json.EndObject();
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace

int RunJunctionsCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  options::Flags flags;
  DefineFlags(flags);
  JunctionEvaluationOptions options;
  const auto read = [&] { return ReadOptions(flags, options); };
  if (auto exit_code = ParseCommandLine(flags, args, "junctions", kUsage, read, out, err)) return *exit_code;
  if (flags.GetBool("all-plans")) return RunAllPlans(flags, options, out, err);
  Result<JunctionFigures> figures = EvaluateJunctions(options);
  if (!figures.ok()) {
    err << "placegraph-eval junctions: " << figures.status().ToString() << "\n";
    return kExitFailed;
  }
  const bool json_only = flags.GetBool("json");
  if (!json_only) PrintFigures(*figures, options, out);
  std::vector<BinSweepPoint> sweep;
  if (flags.GetBool("sweep-bins")) {
    auto swept = Sweep(options);
    if (!swept.ok()) {
      err << "placegraph-eval junctions: " << swept.status().ToString() << "\n";
      return kExitFailed;
    }
    sweep = std::move(swept).value();
    if (!json_only) {
      out << "accuracy vs N_b (C = 5, gamma = 1; trained on the generated set):\n"
          << "   N_b   analog   binary   (without NONE: analog binary)   support vectors: analog binary\n";
      const size_t half = sweep.size() / 2;
      for (size_t i = 0; i < half; ++i) {
        const BinSweepPoint& a = sweep[i];
        const BinSweepPoint& b = sweep[half + i];
        out << std::setw(6) << a.bins << std::fixed << std::setprecision(4) << std::setw(9) << a.accuracy
            << std::setw(9) << b.accuracy << std::setw(12) << a.accuracy_without_none << std::setw(8)
            << b.accuracy_without_none << std::defaultfloat << std::setw(22) << a.support_vectors << std::setw(7)
            << b.support_vectors << "\n";
      }
    }
  }
  std::optional<JunctionMapEvaluation> map;
  if (!flags.GetBool("no-map")) {
    auto mapped = MapJunctions(flags, options);
    if (!mapped.ok()) {
      err << "placegraph-eval junctions: junction map: " << mapped.status().ToString() << "\n";
      return kExitFailed;
    }
    map = std::move(mapped).value();
    if (!json_only) PrintJunctionMap(*map, out);
  }
  cli::JsonWriter json;
  json.BeginObject();
  json.Field("seed", options.seed);
  json.Field("scanner", options.scanner);
  WriteJunctionFigures(*figures, json);
  if (map) WriteJunctionMapFields(*map, json);
  if (!sweep.empty()) {
    json.Key("sweep").BeginArray();
    for (const BinSweepPoint& p : sweep) {
      json.BeginObject();
      json.Field("bins", p.bins);
      json.Field("feature", FeatureName(p.feature));
      json.Field("accuracy", p.accuracy);
      json.Field("accuracy_without_none", p.accuracy_without_none);
      json.Field("support_vectors", p.support_vectors);
      json.EndObject();
    }
    json.EndArray();
  }
  json.EndObject();
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace placegraph::eval
