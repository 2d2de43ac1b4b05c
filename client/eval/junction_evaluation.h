// The junction classifier scored on a floor plan: simulated scans of robots driving into its
// junctions, true types from JunctionTruth, the shipped SVM's answers. placegraph-eval junctions.
#ifndef PLACEGRAPH_CLIENT_EVAL_JUNCTION_EVALUATION_H_
#define PLACEGRAPH_CLIENT_EVAL_JUNCTION_EVALUATION_H_

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "client/cli/json_writer.h"
#include "client/eval/eval_run.h"
#include "client/sim/junction_scan_set.h"
#include "client/sim/world.h"
#include "client/train/junction_confusion.h"
#include "service/core/status.h"
#include "service/mapping/junctions/junction_classifier_interface.h"

namespace placegraph::eval {

// The shipped model in the source tree (data/junction_model.yml.gz).
std::filesystem::path DefaultJunctionModelPath();

struct JunctionEvaluationOptions {
  PlanFiles plan;                       // the floor plan and its ground-truth rooms
  uint64_t seed = 1;                    // poses, noise and clutter
  int scans = 3000;                     // simulated scans over the plan
  std::string scanner = "all";          // sick-180, urg-270, lidar-360, or all three in turn
  std::filesystem::path model = DefaultJunctionModelPath();  // the SVM model file
  sim::JunctionPoseOptions poses;       // as in training: robots driving into a junction
  sim::ClutterOptions clutter;          // people and boxes, as in training
  sim::JunctionTruthOptions truth;      // how true types are read from the plan
  std::filesystem::path failures_png;   // when set: a PNG of each misclassified scan here (JunctionScanRender)
  int max_failure_pngs = 60;            // at most this many, in scan order

  // Names the broken rule: scans >= 1, a known scanner, and the nested options'.
  Status Validate() const;
};

// The scanner models `name` stands for ("all": the three).
Result<std::vector<sim::ScannerModel>> ScannerModelsNamed(const std::string& name);

// `count` scans over the corridors of `world` (rooms the semantics call corridors), each from
// a pose drawn near a uniformly drawn corridor cell (JunctionPoseSampler), scanners in turn.
// Classes come as the plan has them: mostly NONE. InvalidArgument when the plan has no corridor.
Result<std::vector<sim::LabelledScan>> SimulatePlanJunctionScans(const sim::World& world,
                                                                 const JunctionEvaluationOptions& options,
                                                                 const std::vector<sim::ScannerModel>& scanners);

// What placegraph-eval junctions prints: the classifier's figures on the plan's scans. The
// junction-map figures (map_precision, map_recall, map_type_accuracy) belong here too.
struct JunctionFigures {
  std::string plan;
  int scans = 0;
  train::JunctionConfusion confusion;
  std::map<std::string, train::JunctionConfusion> by_scanner;
  int skipped = 0;  // scans the classifier refused (too few usable beams)
};

// Loads the plan and the model, simulates the scans and classifies them.
Result<JunctionFigures> EvaluateJunctions(const JunctionEvaluationOptions& options);

// A confusion as a JSON object: truth → predicted → count.
void WriteJunctionConfusion(const train::JunctionConfusion& confusion, cli::JsonWriter& json);

// The figures as members of the current JSON object: plan, scans, skipped, accuracy,
// accuracy_without_none, confusion (truth → predicted → count), by_scanner.
void WriteJunctionFigures(const JunctionFigures& figures, cli::JsonWriter& json);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_JUNCTION_EVALUATION_H_
