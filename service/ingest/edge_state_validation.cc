#include "service/ingest/edge_state_validation.h"

#include <string>
#include <string_view>

#include "service/core/utf8.h"

namespace placegraph::ingest {

std::optional<Rejection> ValidateEdgeStateReport(const core::EdgeStateReport& report, const ValidationOptions& options) {
  if (auto r = ValidateIds(report.map_id, report.robot_id, options)) return r;
  if (report.reason.size() > kMaxEdgeStateReasonBytes) {
    return Rejection{core::RejectReason::kBadValue, "reason has " + std::to_string(report.reason.size()) +
                                                        " bytes, more than " + std::to_string(kMaxEdgeStateReasonBytes)};
  }
  std::string_view rest = report.reason;
  while (!rest.empty()) {
    const core::CodePoint c = core::DecodeUtf8(rest);
    if (c.length == 0) return Rejection{core::RejectReason::kBadValue, "reason is not well-formed UTF-8"};
    if (core::IsControlCodePoint(c.value)) {
      return Rejection{core::RejectReason::kBadValue, "reason holds a control character: " + core::EscapeText(report.reason)};
    }
    rest.remove_prefix(c.length);
  }
  return std::nullopt;
}

}  // namespace placegraph::ingest
