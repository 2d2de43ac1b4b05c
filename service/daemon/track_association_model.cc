#include "service/daemon/track_association_model.h"

#include "service/core/log.h"
#include "service/daemon/junction_model.h"
#include "service/mapping/edge_objects/svm_track_association.h"

namespace placegraph::daemon {

std::unique_ptr<const mapping::edge_objects::TrackAssociationInterface> LoadTrackAssociationModel(
    const std::string& junction_model) {
  Result<std::optional<std::filesystem::path>> junctions = ResolveJunctionModel(junction_model);
  if (!junctions.ok() || !*junctions) return nullptr;
  const std::filesystem::path path = (*junctions)->parent_path() / kTrackAssociationModelFile;
  auto svm = mapping::edge_objects::SvmTrackAssociation::Load(path, mapping::edge_objects::EdgeObjectOptions{});
  if (!svm.ok()) {
    PG_LOG(kWarning) << "edge objects: gated-bearing association (" << svm.status().message() << ")";
    return nullptr;
  }
  PG_LOG(kInfo) << "edge objects: r1..r8 SVM association loaded from " << path.string();
  return std::move(svm).value();
}

}  // namespace placegraph::daemon
