// `placegraph-eval edge-objects --floorplan F.png [--seed S] [--profile realistic] [--json]`: the
// edge objects a simulated fleet's detections make (topological-localization-edge-weights §3.2),
// mapped with our gated-bearing association and with the paper's r1..r8 SVM (trained on the run
// of seed + 1000), each scored by track link precision/recall and stored-object position error.
//
// The last line is one JSON object:
//   {"plan": "NLB", "seed": 1, "profile": "realistic", "robots": 3, "keyframes": ..., "corridor_edges": ...,
//    "true_objects": ..., "training_pairings": ..., "default": "svm", "best": "svm",
//    "gated_bearing": {"link_precision": ..., "link_recall": ..., "tracks": ..., "objects": ..., "matched": ...,
//                      "object_precision": ..., "median_error_m": ..., "mean_error_m": ...},
//    "svm": {...}}
#include <cstdio>

#include "client/cli/json_writer.h"
#include "client/eval/edge_object_evaluation.h"
#include "client/eval/eval_commands.h"
#include "client/eval/run_flags.h"
#include "client/sim/sensor_profile.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] =
    "usage: placegraph-eval edge-objects --floorplan F.png [--seed S] [--profile ideal|realistic|harsh] [--robots N] "
    "[--save-svm FILE] [--json]\n";

void DefineFlags(options::Flags& flags) {
  DefinePlanFlags(flags, /*with_files=*/true);
  flags.DefineChoice("profile", "realistic", sim::SensorProfileNames(), "the robots' SLAM and sensor errors");
  flags.DefineInt("seed", 1, 0, INT64_MAX, "S", "the mapped run (the SVM trains on seed + 1000)");
  flags.DefineInt("robots", 3, 1, 64, "N", "robots in the fleet");
  flags.DefineString("save-svm", "", "FILE", "write the trained SVM there (data/track_association_model.yml.gz ships it)");
  DefineOutputFlags(flags);
}

void WriteRule(const AssociationScore& r, cli::JsonWriter& json) {
  json.Key(r.name).BeginObject();
  json.Field("link_precision", r.links.precision)
      .Field("link_recall", r.links.recall)
      .Field("tracks", static_cast<uint64_t>(r.tracks))
      .Field("objects", static_cast<uint64_t>(r.positions.objects))
      .Field("matched", static_cast<uint64_t>(r.positions.matched))
      .Field("object_precision", r.positions.precision)
      .Field("median_error_m", r.positions.median_error_m)
      .Field("mean_error_m", r.positions.mean_error_m);
  json.EndObject();
}

void PrintRule(const AssociationScore& r, std::ostream& out) {
  char line[320];
  std::snprintf(line, sizeof line,
                "%-14s links: precision %.3f, recall %.3f (%zu tracks)   objects: %zu stored, %zu within 1 m of a true "
                "one (%.3f), median error %.2f m, mean %.2f m\n",
                r.name.c_str(), r.links.precision, r.links.recall, r.tracks, r.positions.objects, r.positions.matched,
                r.positions.precision, r.positions.median_error_m, r.positions.mean_error_m);
  out << line;
}

}  // namespace

int RunEdgeObjectsCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  options::Flags flags;
  DefineFlags(flags);
  EdgeObjectEvaluationOptions options;
  PlanFiles plan;
  const auto read = [&]() -> Status {
    auto files = ReadPlanFlags(flags, /*with_files=*/true);
    if (!files.ok()) return files.status();
    plan = *files;
    options.run.seed = static_cast<uint64_t>(flags.GetInt("seed"));
    options.run.robots = static_cast<int>(flags.GetInt("robots"));
    options.save_svm = flags.GetString("save-svm");
    sim::ApplySensorProfile(*sim::ParseSensorProfile(flags.GetString("profile")), options.run.simulation);
    return options.Validate();
  };
  if (auto exit_code = ParseCommandLine(flags, args, "edge-objects", kUsage, read, out, err)) return *exit_code;
  auto world = LoadPlanWorld(plan, options.run.seed);
  if (!world.ok()) {
    err << "placegraph-eval edge-objects: " << world.status().ToString() << "\n";
    return kExitFailed;
  }
  auto evaluation = EvaluateEdgeObjects(*world, options);
  if (!evaluation.ok()) {
    err << "placegraph-eval edge-objects: " << evaluation.status().ToString() << "\n";
    return kExitFailed;
  }
  const bool json_only = flags.GetBool("json");
  if (!json_only) {
    out << plan.floorplan.stem().string() << ", seed " << options.run.seed << ", profile " << flags.GetString("profile")
        << ": " << evaluation->keyframes << " keyframes, " << evaluation->corridor_edges << " corridor edges, "
        << evaluation->true_objects << " true objects; SVM trained on " << evaluation->training_pairings
        << " pairings\n";
    for (const AssociationScore& r : evaluation->rules) PrintRule(r, out);
    out << "best: " << evaluation->best << " (the daemon's default: svm, with its shipped model)\n";
  }
  cli::JsonWriter json;
  json.BeginObject();
  json.Field("plan", plan.floorplan.stem().string())
      .Field("seed", static_cast<uint64_t>(options.run.seed))
      .Field("profile", flags.GetString("profile"))
      .Field("robots", static_cast<uint64_t>(options.run.robots))
      .Field("keyframes", static_cast<uint64_t>(evaluation->keyframes))
      .Field("corridor_edges", static_cast<uint64_t>(evaluation->corridor_edges))
      .Field("true_objects", static_cast<uint64_t>(evaluation->true_objects))
      .Field("training_pairings", static_cast<uint64_t>(evaluation->training_pairings))
      .Field("default", "svm")
      .Field("best", evaluation->best);
  for (const AssociationScore& r : evaluation->rules) WriteRule(r, json);
  json.EndObject();
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace placegraph::eval
