// Makes the junction layer's laser classifier from its options: today the shipped SVM model
// (data/junction_model.yml.gz). The daemon and placegraph-eval call it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_JUNCTION_CLASSIFIER_FACTORY_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_JUNCTION_CLASSIFIER_FACTORY_H_

#include <memory>
#include <string>

#include "service/core/status.h"
#include "service/mapping/junctions/junction_classifier_interface.h"

namespace placegraph::mapping::junctions {

// The shipped model, relative to the repository root (placegraph-train-junctions writes it).
inline constexpr char kShippedJunctionModel[] = "data/junction_model.yml.gz";

struct JunctionClassifierOptions {
  std::string model_path = kShippedJunctionModel;  // SVM model file (relative to the working directory)

  // Names the broken rule: model_path not empty.
  Status Validate() const;
};

// The SVM classifier loaded from options.model_path: InvalidArgument for bad options or a file
// holding no valid model, NotFound when the file does not exist.
Result<std::unique_ptr<JunctionClassifierInterface>> CreateJunctionClassifier(const JunctionClassifierOptions& options);

}  // namespace placegraph::mapping::junctions

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_JUNCTION_CLASSIFIER_FACTORY_H_
