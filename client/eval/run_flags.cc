#include "client/eval/run_flags.h"

#include <cstdlib>

#include "client/cli/json_writer.h"
#include "client/eval/eval_commands.h"
#include "client/eval/plan_folder.h"
#include "client/sim/sensor_profile.h"
#include "client/sim/world.h"

namespace placegraph::eval {

void DefinePlanFlags(options::Flags& flags, bool with_files) {
  if (with_files) {
    flags.DefineString("floorplan", "", "F.png", "floor plan (grey PNG, free >= 250)");
    flags.DefineString("gt", "", "G.png", "ground-truth rooms (default: F_gt_segmentation.png beside F)");
  }
  flags.DefineString("resolution", "0.05", "M", "metres per floor-plan pixel");
}

Result<PlanFiles> ReadPlanFlags(const options::Flags& flags, bool with_files) {
  PlanFiles plan;
  const std::string& text = flags.GetString("resolution");
  char* end = nullptr;
  plan.resolution = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(plan.resolution > 0.0)) {
    return InvalidArgument("--resolution must be a number of metres > 0, got '" + text + "'");
  }
  if (!with_files) return plan;
  plan.floorplan = flags.GetString("floorplan");
  if (plan.floorplan.empty()) return InvalidArgument("--floorplan is required");
  plan.ground_truth = flags.GetString("gt").empty() ? sim::GroundTruthPathFor(plan.floorplan)
                                                    : std::filesystem::path(flags.GetString("gt"));
  return plan;
}

void DefineRunFlags(options::Flags& flags) {
  flags.DefineInt("robots", 3, 1, 64, "N", "robots in each simulated fleet");
  flags.DefineInt("seed", 1, 0, INT32_MAX, "S", "seed of the first run; run i uses S + i");
  flags.DefineInt("repeat", 1, 1, 1000, "K", "runs (seeds) to average over");
  flags.DefineChoice("ablate", "none", mapping::st360::AblationNames(), "segmenter part to switch off");
  flags.DefineChoice("profile", "ideal", sim::SensorProfileNames(), "the robots' SLAM and sensor errors");
}

void ReadRunFlags(const options::Flags& flags, PlaceEvaluationOptions& options) {
  options.robots = static_cast<int>(flags.GetInt("robots"));
  options.seed = static_cast<uint64_t>(flags.GetInt("seed"));
  options.repeat = static_cast<int>(flags.GetInt("repeat"));
  options.ablation = *mapping::st360::ParseAblation(flags.GetString("ablate"));
  options.profile = *sim::ParseSensorProfile(flags.GetString("profile"));
}

void DefineOutputFlags(options::Flags& flags) {
  flags.DefineBool("json", "print only the JSON object");
  flags.DefineBool("help", "print this help");
}

std::optional<int> ParseCommandLine(options::Flags& flags, const std::vector<std::string>& args, std::string_view command,
                                    std::string_view usage, const std::function<Status()>& read, std::ostream& out,
                                    std::ostream& err) {
  Status parsed = flags.Parse(args);
  if (parsed.ok() && flags.GetBool("help")) {
    out << usage << flags.Describe();
    return kExitOk;
  }
  if (parsed.ok()) parsed = read();
  if (parsed.ok()) return std::nullopt;
  err << "placegraph-eval " << command << ": " << parsed.message() << "\n\n" << usage << flags.Describe();
  return kExitUsage;
}

std::filesystem::path DefaultFloorplansDir() {
  if (const char* shared = std::getenv("PLACEGRAPH_SHARED_DIR"); shared != nullptr && *shared != '\0') {
    return std::filesystem::path(shared) / "data" / "floorplans";
  }
  const std::filesystem::path beside = std::filesystem::path("..") / "shared" / "data" / "floorplans";
  if (std::filesystem::is_directory(beside)) return beside;
  return (std::filesystem::path(PLACEGRAPH_EVAL_SOURCE_DIR) / ".." / "shared" / "data" / "floorplans")
      .lexically_normal();
}

void DefineFolderFlags(options::Flags& flags) {
  flags.DefineString("floorplans", "", "DIR", "folder of plans (default: the shared benchmark plans)");
  flags.DefineString("split", "", "FILE",
                     "tuning and validation plans, 'tuning NAME' / 'validation NAME' lines (default: DEPARTURES.md's)");
}

std::variant<PlanFolder, int> OpenPlanFolder(const options::Flags& flags, double resolution, std::string_view command,
                                             std::ostream& out, std::ostream& err) {
  const bool default_dir = flags.GetString("floorplans").empty();
  PlanFolder folder;
  if (const std::string& file = flags.GetString("split"); !file.empty()) {
    auto split = ReadPlanSplit(file);
    if (!split.ok()) {
      err << "placegraph-eval " << command << ": --split: " << split.status().message() << "\n";
      return kExitUsage;
    }
    folder.split = std::move(*split);
  } else {
    folder.split = DefaultPlanSplit();
  }
  folder.dir = default_dir ? DefaultFloorplansDir() : std::filesystem::path(flags.GetString("floorplans"));
  auto plans = ListPlans(folder.dir, resolution);
  if (!plans.ok() && default_dir) {
    const std::string why = "no benchmark floor plans: " + plans.status().message() + "; skipped";
    if (!flags.GetBool("json")) out << "placegraph-eval " << command << ": " << why << "\n";
    out << cli::JsonWriter().BeginObject().Field("skipped", why).EndObject().str() << "\n";
    return kExitOk;
  }
  if (!plans.ok()) {
    err << "placegraph-eval " << command << ": " << plans.status().ToString() << "\n";
    return kExitFailed;
  }
  folder.plans = std::move(*plans);
  return folder;
}

}  // namespace placegraph::eval
