// `placegraph-eval import-grid --floorplan F.png` or `--floorplans DIR`: the forks the grid fork
// detector (semantic-fork-topology) imports from a plan's occupancy grid, against the plan's true
// junctions (the simulator's geometric ground truth, TrueJunctions), matched within 1 m.
//
// The last line is one JSON object; for one plan:
//   {"plan": "lab_ipa", "set": "validation", "forks": 21, "true": 20, "matched": 19,
//    "precision": 0.90, "recall": 0.95, "type_accuracy": 0.95, "spurious": 0.10, "corridors": 30}
// for a folder: {"plans": [{...}, ...], "tuning": {"plans": 8, "precision": ..., "recall": ...,
// "type_accuracy": ..., "spurious": ...}, "validation": {...}} (means over the plans of each set).
#include <cstdlib>
#include <filesystem>
#include <utility>
#include <iomanip>
#include <variant>

#include "client/cli/grid_prior.h"
#include "client/cli/json_writer.h"
#include "client/eval/eval_commands.h"
#include "client/eval/eval_run.h"
#include "client/eval/junction_map_scorer.h"
#include "client/eval/run_flags.h"
#include "client/eval/true_junctions.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] =
    "usage: placegraph-eval import-grid (--floorplan F.png | --floorplans DIR) [--resolution M] [--w-min M] [--l-min M] [--json]\n";

struct PlanImport {
  std::string plan;
  PlanSet set = PlanSet::kValidation;
  size_t corridors = 0;
  JunctionMapScore score;
};

void DefineFlags(options::Flags& flags) {
  flags.DefineString("floorplan", "", "F.png", "one floor plan (its _gt_segmentation.png beside it)");
  DefineFolderFlags(flags);
  DefinePlanFlags(flags, /*with_files=*/false);
  const mapping::grid_forks::GridForkOptions defaults;
  flags.DefineString("w-min", std::to_string(defaults.min_road_width_m), "M", "w_min: narrower roads are dropped");
  flags.DefineString("l-min", std::to_string(defaults.min_road_length_m), "M", "l_min: shorter roads are dropped");
  flags.DefineString("corridor-aspect", std::to_string(defaults.corridor_min_aspect), "X",
                     "forks only in free-space pieces at least X widths long (0: everywhere)");
  flags.DefineString("corridor-width", std::to_string(defaults.corridor_max_width_m), "M",
                     "forks only in free-space pieces at most M wide");
  flags.DefineInt("min-candidates", defaults.min_candidates, 1, 1000, "N", "a fork needs this many candidates");
  DefineOutputFlags(flags);
}

constexpr double kFoundRadiusM = 1.0;  // a fork within this of a true junction found it (the target)

// --w-min, --l-min and --min-candidates over the defaults; INVALID_ARGUMENT naming a bad one.
Result<mapping::grid_forks::GridForkOptions> ReadForkOptions(const options::Flags& flags) {
  mapping::grid_forks::GridForkOptions options;
  for (const auto& [name, field] : {std::pair{"w-min", &options.min_road_width_m}, std::pair{"l-min", &options.min_road_length_m},
                                    std::pair{"corridor-aspect", &options.corridor_min_aspect},
                                    std::pair{"corridor-width", &options.corridor_max_width_m}}) {
    const std::string& text = flags.GetString(name);
    char* end = nullptr;
    *field = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') return InvalidArgument(std::string("--") + name + " must be a number, got '" + text + "'");
  }
  options.min_candidates = static_cast<int>(flags.GetInt("min-candidates"));
  if (Status s = options.Validate(); !s.ok()) return s;
  return options;
}

Result<PlanImport> ImportPlan(const PlanFiles& files, const PlanSplit& split,
                              const mapping::grid_forks::GridForkOptions& fork_options) {
  Result<sim::World> world = LoadPlanWorld(files, /*seed=*/1);
  if (!world.ok()) return world.status();
  const RunOptions run;  // the semantics every eval command's runs use: corridors as SimulateRun sees them
  auto truth = TrueJunctions(*world, run.simulation.semantics, run.seed, TrueJunctionOptions{});
  if (!truth.ok()) return truth.status();
  auto forks = cli::DetectGridForks(world->grid, fork_options);
  if (!forks.ok()) return forks.status();
  std::vector<JunctionPoint> built;
  for (const auto& f : forks->forks) built.push_back({f.type, f.position});
  JunctionMapScorerOptions scorer;
  scorer.match_radius_m = kFoundRadiusM;
  auto score = ScoreJunctionMap(built, *truth, scorer);
  if (!score.ok()) return score.status();
  PlanImport out;
  out.plan = files.floorplan.stem().string();
  out.set = split.SetOf(out.plan);
  out.corridors = forks->corridors.size();
  out.score = std::move(score).value();
  return out;
}

double Spurious(const JunctionMapScore& s) { return s.built == 0 ? 0.0 : 1.0 - s.precision; }

void WritePlan(const PlanImport& p, cli::JsonWriter& json) {
  json.Field("plan", p.plan)
      .Field("set", std::string(PlanSetName(p.set)))
      .Field("forks", static_cast<uint64_t>(p.score.built))
      .Field("true", static_cast<uint64_t>(p.score.truth))
      .Field("matched", static_cast<uint64_t>(p.score.matched))
      .Field("precision", p.score.precision)
      .Field("recall", p.score.recall)
      .Field("type_accuracy", p.score.type_accuracy)
      .Field("spurious", Spurious(p.score))
      .Field("corridors", static_cast<uint64_t>(p.corridors));
}

void PrintPlan(const PlanImport& p, std::ostream& out) {
  out << std::left << std::setw(28) << p.plan << std::setw(11) << PlanSetName(p.set) << std::right << std::fixed
      << std::setprecision(3) << " forks " << std::setw(3) << p.score.built << "  true " << std::setw(3)
      << p.score.truth << "  recall " << p.score.recall << "  type " << p.score.type_accuracy << "  spurious "
      << Spurious(p.score) << std::defaultfloat << "\n";
}

// Means over the plans of `set`.
void WriteSet(const std::vector<PlanImport>& plans, PlanSet set, cli::JsonWriter& json, std::ostream* out) {
  double precision = 0, recall = 0, type = 0, spurious = 0;
  size_t n = 0;
  for (const PlanImport& p : plans) {
    if (p.set != set) continue;
    ++n;
    precision += p.score.precision;
    recall += p.score.recall;
    type += p.score.type_accuracy;
    spurious += Spurious(p.score);
  }
  const double k = n == 0 ? 1.0 : static_cast<double>(n);
  json.Key(std::string(PlanSetName(set))).BeginObject();
  json.Field("plans", static_cast<uint64_t>(n))
      .Field("precision", precision / k)
      .Field("recall", recall / k)
      .Field("type_accuracy", type / k)
      .Field("spurious", spurious / k);
  json.EndObject();
  if (out) {
    *out << PlanSetName(set) << " (" << n << " plans): " << std::fixed << std::setprecision(3) << "recall "
         << recall / k << ", type accuracy " << type / k << ", spurious " << spurious / k << ", precision "
         << precision / k << std::defaultfloat << "\n";
  }
}

}  // namespace

int RunImportGridCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  options::Flags flags;
  DefineFlags(flags);
  double resolution = 0.05;
  mapping::grid_forks::GridForkOptions fork_options;
  const auto read = [&]() -> Status {
    auto plan = ReadPlanFlags(flags, /*with_files=*/false);
    if (!plan.ok()) return plan.status();
    resolution = plan->resolution;
    auto forks = ReadForkOptions(flags);
    if (!forks.ok()) return forks.status();
    fork_options = *forks;
    return Status::Ok();
  };
  if (auto exit_code = ParseCommandLine(flags, args, "import-grid", kUsage, read, out, err)) return *exit_code;
  const bool json_only = flags.GetBool("json");
  cli::JsonWriter json;
  if (!flags.GetString("floorplan").empty()) {
    PlanFiles files;
    files.floorplan = flags.GetString("floorplan");
    files.ground_truth = sim::GroundTruthPathFor(files.floorplan);
    files.resolution = resolution;
    auto plan = ImportPlan(files, DefaultPlanSplit(), fork_options);
    if (!plan.ok()) {
      err << "placegraph-eval import-grid: " << plan.status().ToString() << "\n";
      return kExitFailed;
    }
    if (!json_only) PrintPlan(*plan, out);
    json.BeginObject();
    WritePlan(*plan, json);
    json.EndObject();
    out << json.str() << "\n";
    return kExitOk;
  }
  auto folder = OpenPlanFolder(flags, resolution, "import-grid", out, err);
  if (const int* exit_code = std::get_if<int>(&folder)) return *exit_code;
  const PlanFolder& plans = std::get<PlanFolder>(folder);
  std::vector<PlanImport> imports;
  for (const PlanFiles& files : plans.plans) {
    auto plan = ImportPlan(files, plans.split, fork_options);
    if (!plan.ok()) {
      err << "placegraph-eval import-grid: " << files.floorplan.string() << ": " << plan.status().ToString() << "\n";
      return kExitFailed;
    }
    if (!json_only) PrintPlan(*plan, out);
    imports.push_back(std::move(plan).value());
  }
  json.BeginObject();
  json.Key("plans").BeginArray();
  for (const PlanImport& p : imports) {
    json.BeginObject();
    WritePlan(p, json);
    json.EndObject();
  }
  json.EndArray();
  WriteSet(imports, PlanSet::kTuning, json, json_only ? nullptr : &out);
  WriteSet(imports, PlanSet::kValidation, json, json_only ? nullptr : &out);
  json.EndObject();
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace placegraph::eval
