// Refuses a localize request the evaluation function cannot read, with the error code the reply
// carries and a message naming what is wrong. LocalizePath calls it before any search.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_LOCALIZE_REQUEST_VALIDATION_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_LOCALIZE_REQUEST_VALIDATION_H_

#include "service/core/queries.h"
#include "service/core/status.h"
#include "service/mapping/localization/path_localizer_options.h"

namespace placegraph::mapping::localization {

struct RequestCheck {
  core::LocalizeError error = core::LocalizeError::kNone;
  Status status;  // InvalidArgument naming the field when error is set
};

// kEmptyPath: no steps, or no node at all (started inside an edge and still inside it);
// kTooLong: more steps than options.max_steps; kBadValue: a NaN, infinite or negative length, a
// NaN or infinite turn or object distance, a junction type out of range, kNone before the last
// step, or a detected first node without its type.
RequestCheck ValidateLocalizeRequest(const core::LocalizeRequest& request, const PathLocalizerOptions& options);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_LOCALIZE_REQUEST_VALIDATION_H_
