#include "client/train/junction_training.h"

#include <utility>

namespace placegraph::train {

namespace junctions = mapping::junctions;

Status JunctionTrainingOptions::Validate() const {
  for (const Status& s : {scans.Validate(), signature.Validate(), selection.Validate(), parameters.Validate()}) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Result<SignatureSet> SignaturesOf(const std::vector<sim::LabelledScan>& scans,
                                  const junctions::ScanSignatureOptions& signature) {
  SignatureSet out;
  out.samples.reserve(scans.size());
  for (const sim::LabelledScan& s : scans) {
    Result<std::vector<float>> d = junctions::ScanSignature(s.scan, signature);
    if (!d.ok()) {
      if (d.status().code() != ErrorCode::kInvalidArgument) return d.status();
      ++out.skipped;  // the set's scans are well formed: too few usable beams
      continue;
    }
    out.samples.push_back({std::move(d).value(), s.truth});
  }
  return out;
}

Result<TrainedJunctionModel> TrainJunctionModel(const JunctionTrainingOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  Result<std::vector<sim::LabelledScan>> scans = sim::GenerateJunctionScanSet(options.scans);
  if (!scans.ok()) return scans.status();
  Result<SignatureSet> set = SignaturesOf(*scans, options.signature);
  if (!set.ok()) return set.status();
  TrainedJunctionModel out;
  out.skipped = set->skipped;
  for (const auto& s : set->samples) ++out.class_counts[static_cast<size_t>(s.type)];
  junctions::SvmParameters parameters = options.parameters;
  if (options.cross_validate) {
    Result<junctions::ModelSelection> selection =
        junctions::SelectSvmParameters(set->samples, options.signature, options.selection);
    if (!selection.ok()) return selection.status();
    parameters = selection->best;
    out.selection = std::move(selection).value();
  }
  auto classifier = junctions::SvmJunctionClassifier::Train(set->samples, options.signature, parameters);
  if (!classifier.ok()) return classifier.status();
  out.classifier = std::move(classifier).value();
  return out;
}

}  // namespace placegraph::train
