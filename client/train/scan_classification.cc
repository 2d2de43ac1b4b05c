#include "client/train/scan_classification.h"

namespace placegraph::train {

ScanClassification ClassifyLabelledScans(const mapping::junctions::JunctionClassifierInterface& classifier,
                                         const std::vector<sim::LabelledScan>& scans) {
  ScanClassification out;
  for (const sim::LabelledScan& s : scans) {
    Result<core::JunctionType> type = classifier.Classify(s.scan);
    if (!type.ok()) {
      ++out.skipped;
      continue;
    }
    out.confusion.Add(s.truth, *type);
    out.by_scanner[s.scanner].Add(s.truth, *type);
  }
  return out;
}

}  // namespace placegraph::train
