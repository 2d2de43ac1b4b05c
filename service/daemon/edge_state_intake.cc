#include "service/daemon/edge_state_intake.h"

#include "service/core/log.h"
#include "service/ingest/edge_state_validation.h"

namespace placegraph::daemon {

void TakeEdgeStateReport(const core::EdgeStateReport& report, const ingest::ValidationOptions& validation,
                         EdgeHandler& edges, const RefuseReport& refuse) {
  if (std::optional<ingest::Rejection> bad = ingest::ValidateEdgeStateReport(report, validation)) {
    refuse(report, std::move(*bad));
    return;
  }
  EdgeHandler::ReportOutcome outcome = edges.Report(report);
  if (outcome.refused == core::RejectReason::kNone) return;
  PG_LOG(kInfo) << "edge state report of robot " << report.robot_id << " refused: " << outcome.message;
  refuse(report, {outcome.refused, std::move(outcome.message)});
}

}  // namespace placegraph::daemon
