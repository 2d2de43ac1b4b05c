// Accuracy against the number of signature bins N_b for analog and binary features: the
// paper's Fig. 7a (and the support vectors of Fig. 7b). placegraph-eval junctions --sweep-bins.
#ifndef PLACEGRAPH_CLIENT_EVAL_JUNCTION_BIN_SWEEP_H_
#define PLACEGRAPH_CLIENT_EVAL_JUNCTION_BIN_SWEEP_H_

#include <vector>

#include "client/sim/junction_scan_set.h"
#include "service/core/status.h"
#include "service/mapping/junctions/scan_signature.h"
#include "service/mapping/junctions/svm_junction_classifier.h"

namespace placegraph::eval {

struct BinSweepPoint {
  int bins = 0;  // N_b
  mapping::junctions::SignatureFeature feature = mapping::junctions::SignatureFeature::kAnalog;
  double accuracy = 0.0;
  double accuracy_without_none = 0.0;
  int support_vectors = 0;
};

// For each N_b in `bins` and each feature: an SVM with `parameters` trained on `training`'s
// signatures, scored on `test`'s. The errors of training.
Result<std::vector<BinSweepPoint>> SweepSignatureBins(const std::vector<sim::LabelledScan>& training,
                                                      const std::vector<sim::LabelledScan>& test,
                                                      const std::vector<int>& bins,
                                                      const mapping::junctions::SvmParameters& parameters);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_JUNCTION_BIN_SWEEP_H_
