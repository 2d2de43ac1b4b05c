#include "client/eval/junction_bin_sweep.h"

#include "client/train/junction_training.h"
#include "client/train/scan_classification.h"

namespace placegraph::eval {

namespace junctions = mapping::junctions;

Result<std::vector<BinSweepPoint>> SweepSignatureBins(const std::vector<sim::LabelledScan>& training,
                                                      const std::vector<sim::LabelledScan>& test,
                                                      const std::vector<int>& bins,
                                                      const junctions::SvmParameters& parameters) {
  std::vector<BinSweepPoint> out;
  for (const junctions::SignatureFeature feature :
       {junctions::SignatureFeature::kAnalog, junctions::SignatureFeature::kBinary}) {
    for (const int n : bins) {
      junctions::ScanSignatureOptions signature;
      signature.num_bins = n;
      signature.feature = feature;
      Result<train::SignatureSet> set = train::SignaturesOf(training, signature);
      if (!set.ok()) return set.status();
      auto model = junctions::SvmJunctionClassifier::Train(set->samples, signature, parameters);
      if (!model.ok()) return model.status();
      const train::ScanClassification result = train::ClassifyLabelledScans(**model, test);
      out.push_back({n, feature, result.confusion.Accuracy(), result.confusion.AccuracyWithoutNone(),
                     (*model)->support_vector_count()});
    }
  }
  return out;
}

}  // namespace placegraph::eval
