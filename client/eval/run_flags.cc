#include "client/eval/run_flags.h"

#include <cstdlib>
#include <string>

namespace placegraph::eval {

void DefineRunFlags(cli::Flags& flags) {
  flags.DefineInt("robots", 3, 1, 64, "N", "robots in each simulated fleet");
  flags.DefineInt("seed", 1, 0, INT32_MAX, "S", "seed of the first run; run i uses S + i");
  flags.DefineInt("repeat", 1, 1, 1000, "K", "runs (seeds) to average over");
  flags.DefineChoice("ablate", "none", AblationNames(), "segmenter part to switch off");
  flags.DefineString("resolution", "0.05", "M", "metres per floor-plan pixel");
  flags.DefineBool("json", "print only the JSON object");
  flags.DefineBool("help", "print this help");
}

Result<double> ParseResolution(const std::string& text) {
  char* end = nullptr;
  const double resolution = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(resolution > 0.0)) {
    return InvalidArgument("--resolution must be a number of metres > 0, got '" + text + "'");
  }
  return resolution;
}

Status ReadRunFlags(const cli::Flags& flags, PlaceEvaluationOptions& options) {
  auto resolution = ParseResolution(flags.GetString("resolution"));
  if (!resolution.ok()) return resolution.status();
  options.plan.resolution = *resolution;
  options.robots = static_cast<int>(flags.GetInt("robots"));
  options.seed = static_cast<uint64_t>(flags.GetInt("seed"));
  options.repeat = static_cast<int>(flags.GetInt("repeat"));
  options.ablation = *ParseAblation(flags.GetString("ablate"));
  return Status::Ok();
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

}  // namespace placegraph::eval
