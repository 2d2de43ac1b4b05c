#include "service/mapping/localization/localize_request_validation.h"

#include <cmath>
#include <string>

namespace placegraph::mapping::localization {
namespace {

RequestCheck Refuse(core::LocalizeError error, const std::string& message) {
  return {error, InvalidArgument("localize: " + message)};
}

bool InRange(core::JunctionType t) { return static_cast<int>(t) <= static_cast<int>(core::JunctionType::kCross); }

}  // namespace

RequestCheck ValidateLocalizeRequest(const core::LocalizeRequest& request, const PathLocalizerOptions& options) {
  using core::JunctionType;
  using core::LocalizeError;
  const size_t n = request.steps.size();
  if (n == 0) return Refuse(LocalizeError::kEmptyPath, "the observed path has no steps");
  if (n > options.max_steps) {
    return Refuse(LocalizeError::kTooLong, "the observed path has " + std::to_string(n) + " steps, at most " +
                                               std::to_string(options.max_steps) + " are allowed");
  }
  if (!InRange(request.first_junction)) {
    return Refuse(LocalizeError::kBadValue, "first_junction has no junction type (" +
                                                std::to_string(static_cast<int>(request.first_junction)) + ")");
  }
  if (request.first_node_detected && request.first_junction == JunctionType::kNone) {
    return Refuse(LocalizeError::kBadValue, "first_node_detected is set but first_junction is NONE");
  }
  for (size_t k = 0; k < n; ++k) {
    const core::ObservedStep& step = request.steps[k];
    const std::string at = "step " + std::to_string(k) + ": ";
    if (!InRange(step.junction)) {
      return Refuse(LocalizeError::kBadValue,
                    at + "junction has no junction type (" + std::to_string(static_cast<int>(step.junction)) + ")");
    }
    if (step.junction == JunctionType::kNone && k + 1 < n) {
      return Refuse(LocalizeError::kBadValue, at + "junction NONE (still inside an edge) is allowed on the last step only");
    }
    if (!std::isfinite(step.travelled_m) || step.travelled_m < 0) {
      return Refuse(LocalizeError::kBadValue, at + "travelled_m must be finite and >= 0, not " + std::to_string(step.travelled_m));
    }
    if (!std::isfinite(step.turn_rad)) return Refuse(LocalizeError::kBadValue, at + "turn_rad must be finite");
    for (size_t i = 0; i < step.objects.size(); ++i) {
      const core::ObservedObject& o = step.objects[i];
      if (!std::isfinite(o.d_n_m) || !std::isfinite(o.d_e_m)) {
        return Refuse(LocalizeError::kBadValue, at + "object " + std::to_string(i) + ": d_n_m and d_e_m must be finite");
      }
    }
  }
  if (!request.first_node_detected && n == 1 && request.steps[0].junction == JunctionType::kNone) {
    return Refuse(LocalizeError::kEmptyPath,
                  "the observed path has no node: it started inside an edge and has not reached a junction yet");
  }
  return {};
}

}  // namespace placegraph::mapping::localization
