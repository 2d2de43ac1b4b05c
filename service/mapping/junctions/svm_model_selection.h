// C and γ of the junction SVM chosen by k-fold cross-validation over a grid (lidar-signature-
// node-classification §5: 5-fold on the training set). placegraph-train-junctions calls it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SVM_MODEL_SELECTION_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SVM_MODEL_SELECTION_H_

#include <cstdint>
#include <vector>

#include "service/core/status.h"
#include "service/mapping/junctions/scan_signature.h"
#include "service/mapping/junctions/svm_junction_classifier.h"

namespace placegraph::mapping::junctions {

struct SvmModelSelectionOptions {
  std::vector<double> c_grid = {2.5, 5.0, 10.0, 20.0};     // C values tried, around the paper's C = 5 (§5)
  std::vector<double> gamma_grid = {0.25, 0.5, 1.0, 2.0};  // γ values tried, around the paper's γ = 1 (§5)
  int folds = 5;                                      // k of k-fold cross-validation (§5: 5)
  uint64_t seed = 1;                                  // shuffles samples into folds (per class: stratified)

  // Names the broken rule: grids non-empty with values > 0, folds >= 2.
  Status Validate() const;
};

struct GridPoint {
  SvmParameters parameters;
  double accuracy = 0.0;  // share of held-out samples classified right, over all folds
};

struct ModelSelection {
  SvmParameters best;          // the highest accuracy; ties go to the earlier grid point
  double best_accuracy = 0.0;
  std::vector<GridPoint> grid;  // C-major, in grid order
};

// Each sample is held out once; folds are stratified by class. InvalidArgument for bad options
// or fewer samples of a class than folds; the errors of SvmJunctionClassifier::Train.
Result<ModelSelection> SelectSvmParameters(const std::vector<LabelledSignature>& samples,
                                           const ScanSignatureOptions& signature,
                                           const SvmModelSelectionOptions& options);

}  // namespace placegraph::mapping::junctions

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SVM_MODEL_SELECTION_H_
