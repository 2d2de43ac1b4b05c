#include "service/mapping/junctions/svm_model_selection.h"

#include <map>
#include <random>
#include <string>
#include <utility>

namespace placegraph::mapping::junctions {

Status SvmModelSelectionOptions::Validate() const {
  if (c_grid.empty() || gamma_grid.empty()) return InvalidArgument("model selection: c_grid and gamma_grid must not be empty");
  for (const double c : c_grid) {
    if (!(c > 0.0)) return InvalidArgument("model selection: every C must be > 0");
  }
  for (const double g : gamma_grid) {
    if (!(g > 0.0)) return InvalidArgument("model selection: every gamma must be > 0");
  }
  if (folds < 2) return InvalidArgument("model selection: folds must be >= 2");
  return Status::Ok();
}

Result<ModelSelection> SelectSvmParameters(const std::vector<LabelledSignature>& samples,
                                           const ScanSignatureOptions& signature,
                                           const SvmModelSelectionOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  // Stratified folds: each class's samples shuffled, then dealt round-robin.
  std::map<core::JunctionType, std::vector<size_t>> by_class;
  for (size_t i = 0; i < samples.size(); ++i) by_class[samples[i].type].push_back(i);
  std::mt19937_64 rng(options.seed);
  std::vector<int> fold_of(samples.size());
  for (auto& [type, indices] : by_class) {
    if (indices.size() < static_cast<size_t>(options.folds)) {
      return InvalidArgument("model selection: class " + std::to_string(static_cast<int>(type)) + " has " +
                             std::to_string(indices.size()) + " samples, fewer than the " +
                             std::to_string(options.folds) + " folds");
    }
    for (size_t k = indices.size(); k > 1; --k) std::swap(indices[k - 1], indices[rng() % k]);
    for (size_t k = 0; k < indices.size(); ++k) fold_of[indices[k]] = static_cast<int>(k % options.folds);
  }

  ModelSelection out;
  out.best_accuracy = -1.0;
  for (const double c : options.c_grid) {
    for (const double gamma : options.gamma_grid) {
      const SvmParameters parameters{c, gamma};
      size_t right = 0;
      for (int fold = 0; fold < options.folds; ++fold) {
        std::vector<LabelledSignature> train;
        std::vector<size_t> held_out;
        for (size_t i = 0; i < samples.size(); ++i) {
          if (fold_of[i] == fold) {
            held_out.push_back(i);
          } else {
            train.push_back(samples[i]);
          }
        }
        auto model = SvmJunctionClassifier::Train(train, signature, parameters);
        if (!model.ok()) return model.status();
        for (const size_t i : held_out) {
          Result<core::JunctionType> type = (*model)->ClassifySignature(samples[i].signature);
          if (!type.ok()) return type.status();
          right += *type == samples[i].type ? 1 : 0;
        }
      }
      const double accuracy = samples.empty() ? 0.0 : static_cast<double>(right) / static_cast<double>(samples.size());
      out.grid.push_back({parameters, accuracy});
      if (accuracy > out.best_accuracy) {
        out.best_accuracy = accuracy;
        out.best = parameters;
      }
    }
  }
  return out;
}

}  // namespace placegraph::mapping::junctions
