// `placegraph-eval places`: simulates a fleet on one floor plan K times, maps each run with the
// real mapping library (or through a real placegraphd with --via-daemon), scores it (Table I).
//
// The last line is one JSON object:
//   {"plan": "lab_ipa", "robots": 3, "repeat": 5, "seed": 1, "ablate": "none", "via_daemon": false,
//    "tp": 9.8, "tp_std": 0.4, "fp": ..., "fn": ..., "precision": ..., "recall": ..., "ntn": ...,
//    "rtn": ..., "rr": ..., (each with its "_std"), "keyframes": 2115, "ms_per_keyframe": 0.21,
//    "runs": [{"seed": 1, "tp": 10, ..., "keyframes": 423}, ...]}
#include <filesystem>

#include "client/cli/json_writer.h"
#include "client/eval/daemon_mapping.h"
#include "client/eval/eval_commands.h"
#include "client/eval/place_evaluation.h"
#include "client/eval/run_flags.h"
#include "client/eval/score_table.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] = "usage: placegraph-eval places --floorplan F.png [--gt F_gt.png] [flags]\n";

void DefineFlags(options::Flags& flags) {
  DefinePlanFlags(flags, /*with_files=*/true);
  DefineRunFlags(flags);
  DefineOutputFlags(flags);
  flags.DefineString("png", "", "OUT.png", "draw the first run's places over the plan");
  flags.DefineBool("via-daemon", "map through a real placegraphd over DDS instead of in-process");
  flags.DefineInt("domain", 77, 0, 232, "N", "DDS domain of the private placegraphd (--via-daemon)");
  flags.DefineString("placegraphd", "", "PATH", "the daemon binary (default: the build tree's, else PATH)");
}

Status ReadOptions(const options::Flags& flags, PlaceEvaluationOptions& options) {
  auto plan = ReadPlanFlags(flags, /*with_files=*/true);
  if (!plan.ok()) return plan.status();
  options.plan = *plan;
  ReadRunFlags(flags, options);
  options.png = flags.GetString("png");
  options.via_daemon = flags.GetBool("via-daemon");
  options.daemon.domain = static_cast<int>(flags.GetInt("domain"));
  options.daemon.placegraphd =
      flags.GetString("placegraphd").empty() ? DefaultPlacegraphdPath()
                                             : std::filesystem::path(flags.GetString("placegraphd"));
  return options.Validate();
}

}  // namespace

int RunPlacesCommand(const std::vector<std::string>& args, const SegmenterFactory& segmenters, std::ostream& out,
                     std::ostream& err) {
  options::Flags flags;
  DefineFlags(flags);
  PlaceEvaluationOptions options;
  const auto read = [&] { return ReadOptions(flags, options); };
  if (auto exit_code = ParseCommandLine(flags, args, "places", kUsage, read, out, err)) return *exit_code;
  auto evaluation = EvaluatePlaces(options, segmenters);
  if (!evaluation.ok()) {
    err << "placegraph-eval places: " << evaluation.status().ToString() << "\n";
    return kExitFailed;
  }
  if (!flags.GetBool("json")) {
    out << evaluation->plan << ": " << options.robots << " robots, " << options.repeat << " run(s) from seed "
        << options.seed << ", ablate " << AblationName(options.ablation) << ", "
        << (options.via_daemon ? "through placegraphd" : "in-process") << "\n";
    ScoreTable table("SEED");
    for (const SeedScore& run : evaluation->runs) table.AddRow(std::to_string(run.seed), run.score);
    table.AddRow("mean", evaluation->summary);
    table.Print(out);
    if (!options.png.empty()) out << "drawn: " << options.png.string() << "\n";
  }
  cli::JsonWriter json;
  json.BeginObject();
  WritePlaceEvaluation(options, *evaluation, json);
  json.EndObject();
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace placegraph::eval
