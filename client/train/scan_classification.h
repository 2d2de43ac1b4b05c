// Classifies labelled scans with a junction classifier and tallies the confusion, overall and
// per scanner model. Training (held-out buildings) and placegraph-eval junctions use it.
#ifndef PLACEGRAPH_CLIENT_TRAIN_SCAN_CLASSIFICATION_H_
#define PLACEGRAPH_CLIENT_TRAIN_SCAN_CLASSIFICATION_H_

#include <map>
#include <string>
#include <vector>

#include "client/sim/junction_scan_set.h"
#include "client/train/junction_confusion.h"
#include "service/mapping/junctions/junction_classifier_interface.h"

namespace placegraph::train {

struct ScanClassification {
  JunctionConfusion confusion;
  std::map<std::string, JunctionConfusion> by_scanner;  // by ScannerModel::name
  int skipped = 0;  // scans the classifier refused (too few usable beams)
};

ScanClassification ClassifyLabelledScans(const mapping::junctions::JunctionClassifierInterface& classifier,
                                         const std::vector<sim::LabelledScan>& scans);

}  // namespace placegraph::train

#endif  // PLACEGRAPH_CLIENT_TRAIN_SCAN_CLASSIFICATION_H_
