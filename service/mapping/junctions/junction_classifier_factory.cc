#include "service/mapping/junctions/junction_classifier_factory.h"

#include "service/mapping/junctions/svm_junction_classifier.h"

namespace placegraph::mapping::junctions {

Status JunctionClassifierOptions::Validate() const {
  if (model_path.empty()) return InvalidArgument("junction classifier: model_path must not be empty");
  return Status::Ok();
}

Result<std::unique_ptr<JunctionClassifierInterface>> CreateJunctionClassifier(const JunctionClassifierOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  auto svm = SvmJunctionClassifier::Load(options.model_path);
  if (!svm.ok()) return svm.status();
  return std::unique_ptr<JunctionClassifierInterface>(std::move(svm).value());
}

}  // namespace placegraph::mapping::junctions
