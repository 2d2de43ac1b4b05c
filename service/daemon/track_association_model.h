// The edge objects' association model (the r1..r8 SVM, topological-localization-edge-weights
// §3.2): found beside the junction model and loaded once at start. Daemon::Start calls it.
#ifndef PLACEGRAPH_SERVICE_DAEMON_TRACK_ASSOCIATION_MODEL_H_
#define PLACEGRAPH_SERVICE_DAEMON_TRACK_ASSOCIATION_MODEL_H_

#include <memory>
#include <string>

#include "service/mapping/edge_objects/track_association_interface.h"

namespace placegraph::daemon {

// The file the association model ships as, beside data/junction_model.yml.gz.
inline constexpr char kTrackAssociationModelFile[] = "track_association_model.yml.gz";

// The SVM association from kTrackAssociationModelFile in the folder the junction model
// (`junction_model`, as --junction-model names it) resolves to; null when there is none or it does
// not load (the edge objects then use the gated-bearing association; the log says which and why).
std::unique_ptr<const mapping::edge_objects::TrackAssociationInterface> LoadTrackAssociationModel(
    const std::string& junction_model);

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_TRACK_ASSOCIATION_MODEL_H_
