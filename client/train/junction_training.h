// The junction SVM as placegraph-train-junctions makes it: labelled scans from generated
// buildings, their signatures, C and γ by cross-validation, the model trained on all of them.
#ifndef PLACEGRAPH_CLIENT_TRAIN_JUNCTION_TRAINING_H_
#define PLACEGRAPH_CLIENT_TRAIN_JUNCTION_TRAINING_H_

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "client/sim/junction_scan_set.h"
#include "client/train/junction_class_names.h"
#include "service/core/status.h"
#include "service/mapping/junctions/scan_signature.h"
#include "service/mapping/junctions/svm_junction_classifier.h"
#include "service/mapping/junctions/svm_model_selection.h"

namespace placegraph::train {

struct JunctionTrainingOptions {
  sim::JunctionScanSetOptions scans;                      // the labelled scans: seed, buildings, scanners
  mapping::junctions::ScanSignatureOptions signature;     // §3.1 (N_b = 50, analog)
  mapping::junctions::SvmModelSelectionOptions selection;  // the C × γ grid, 5 folds (§5)
  bool cross_validate = true;                             // false: train with `parameters` directly
  mapping::junctions::SvmParameters parameters;           // used when cross_validate is false (§5: C = 5, γ = 1)

  // The nested options' rules.
  Status Validate() const;
};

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
