// Takes robots' edge state reports (placegraph/v1/edge_states) for the daemon: checks them as
// every robot sample is checked, then applies them through the edge handler, as the CLI's
// `edge block|open` is applied. No acks: a refused report is counted and rejected by reason.
#ifndef PLACEGRAPH_SERVICE_DAEMON_EDGE_STATE_INTAKE_H_
#define PLACEGRAPH_SERVICE_DAEMON_EDGE_STATE_INTAKE_H_

#include <functional>

#include "service/core/edge_state.h"
#include "service/daemon/edge_handler.h"
#include "service/ingest/validation.h"

namespace placegraph::daemon {

// Refuses the report with `rejection` (the daemon: IngestPipeline::RefuseSample, kind edge_state,
// sample id the edge id).
using RefuseReport = std::function<void(const core::EdgeStateReport&, ingest::Rejection)>;

// Validates `report` (ingest/edge_state_validation.h), then applies it (EdgeHandler::Report);
// whatever refuses it goes to `refuse`. Any thread.
void TakeEdgeStateReport(const core::EdgeStateReport& report, const ingest::ValidationOptions& validation,
                         EdgeHandler& edges, const RefuseReport& refuse);

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_EDGE_STATE_INTAKE_H_
