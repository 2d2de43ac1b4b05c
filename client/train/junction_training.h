// The junction SVM as placegraph-train-junctions makes it: labelled scans from generated
// buildings, their signatures, C and γ by cross-validation, the model trained on all of them.
#ifndef PLACEGRAPH_CLIENT_TRAIN_JUNCTION_TRAINING_H_
#define PLACEGRAPH_CLIENT_TRAIN_JUNCTION_TRAINING_H_

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "client/sim/junction_scan_set.h"
#include "client/train/junction_class_names.h"
#include "service/core/status.h"
#include "service/mapping/junctions/scan_signature.h"
#include "service/mapping/junctions/svm_junction_classifier.h"
#include "service/mapping/junctions/svm_model_selection.h"

namespace placegraph::train {

// The plans DefaultPlanSplit() (client/eval/plan_split.h) calls tuning plans: training may draw
// scans of these and no other (plan_split_test checks the two lists agree).
std::vector<std::string> TuningPlanNames();

struct JunctionTrainingOptions {
  sim::JunctionScanSetOptions scans;                      // the labelled scans: seed, buildings, scanners
  std::vector<std::filesystem::path> plans;               // floor plans (PNG, ground truth beside) whose scans join
  int plan_scans_per_class = 100;                         // scans of each junction class drawn per plan
  int plan_none_scans = 600;                              // and of NONE (more: the prior robots meet, mostly NONE)
  // Along a simulated fleet's tours of each plan (path_junction_scans.h): scans as the layer classifies
  // them, rooms and doors too; at most this many of the junction classes and of NONE a plan (0: none).
  int path_junction_scans = 0;
  int path_none_scans = 0;
  mapping::junctions::ScanSignatureOptions signature;     // §3.1 (N_b = 50, analog)
  mapping::junctions::SvmModelSelectionOptions selection;  // the C × γ grid, 5 folds (§5)
  bool cross_validate = true;                             // false: train with `parameters` directly
  mapping::junctions::SvmParameters parameters;           // used when cross_validate is false (§5: C = 5, γ = 1)

  // The nested options' rules; plan scans >= 1 a class when plans are given, path scans >= 0.
  Status Validate() const;
};

// The training scans: the generated set, then each plan's balanced draw (seed scans.seed + plan
// index, building index buildings + plan index) and its path draw (tours of seed 1000 + plan index). A plan that does not load: its error.
Result<std::vector<sim::LabelledScan>> TrainingScans(const JunctionTrainingOptions& options);

struct SignatureSet {
  std::vector<mapping::junctions::LabelledSignature> samples;
  size_t skipped = 0;  // scans with too few usable beams (ScanSignature's InvalidArgument)
};

// The signature of every scan; a scan ScanSignature refuses (InvalidArgument: too few usable
// beams, for well-formed scans) is skipped and counted.
Result<SignatureSet> SignaturesOf(const std::vector<sim::LabelledScan>& scans,
                                  const mapping::junctions::ScanSignatureOptions& signature);

struct TrainedJunctionModel {
  std::unique_ptr<mapping::junctions::SvmJunctionClassifier> classifier;
  std::optional<mapping::junctions::ModelSelection> selection;  // when cross-validated
  std::array<int, kJunctionClasses> class_counts{};             // training samples per class
  size_t skipped = 0;                                           // scans without a signature
};

// Generates the scans, cross-validates (if asked) and trains on every sample.
Result<TrainedJunctionModel> TrainJunctionModel(const JunctionTrainingOptions& options);

}  // namespace placegraph::train

#endif  // PLACEGRAPH_CLIENT_TRAIN_JUNCTION_TRAINING_H_
