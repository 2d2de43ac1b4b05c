#include "service/daemon/prior_junctions_handler.h"

#include <cmath>
#include <string>

#include "service/core/log.h"

namespace placegraph::daemon {
namespace {

constexpr double kMaxCoordinateM = 1e6;  // a building is smaller than 1000 km

bool InRange(double v) { return std::isfinite(v) && std::abs(v) <= kMaxCoordinateM; }

}  // namespace

Status CheckPriorRequest(const core::ImportPriorRequest& request) {
  if (request.map_id.empty()) return InvalidArgument("map id is empty");
  for (size_t i = 0; i < request.junctions.size(); ++i) {
    const core::PriorJunction& j = request.junctions[i];
    const std::string where = "prior junction " + std::to_string(i);
    if (j.type == core::JunctionType::kNone) return InvalidArgument(where + " has type NONE (END, T, L or CROSS)");
    if (!InRange(j.x) || !InRange(j.y)) return InvalidArgument(where + " has a position that is not finite or out of range");
  }
  for (size_t i = 0; i < request.corridors.size(); ++i) {
    const core::PriorCorridor& c = request.corridors[i];
    const std::string where = "prior corridor " + std::to_string(i);
    if (c.from_index >= request.junctions.size() || c.to_index >= request.junctions.size()) {
      return InvalidArgument(where + " names a junction the request does not hold");
    }
    if (c.from_index >= c.to_index) return InvalidArgument(where + " must have from_index < to_index");
    if (!InRange(c.length_m) || c.length_m < 0.0) return InvalidArgument(where + " has a length that is not >= 0");
    if (!InRange(c.width_m) || c.width_m < 0.0) return InvalidArgument(where + " has a width that is not >= 0");
  }
  return Status::Ok();
}

core::ImportPriorReply PriorJunctionsHandler::Handle(const core::ImportPriorRequest& request) {
  core::ImportPriorReply reply;
  if (Status s = CheckPriorRequest(request); !s.ok()) {
    rejected_.fetch_add(1);
    PG_LOG(kWarning) << "import_prior for map '" << request.map_id << "' refused: " << s.message();
    reply.status = s;
    return reply;
  }
  if (Status s = store_->CreateMap(request.map_id); !s.ok() && s.code() != ErrorCode::kAlreadyExists) {
    reply.status = s;
    return reply;
  }
  storage::PriorLayer layer{request.source, request.junctions, request.corridors};
  if (Status s = store_->ReplacePriorLayer(request.map_id, layer); !s.ok()) {
    reply.status = s;
    return reply;
  }
  PG_LOG(kInfo) << "map '" << request.map_id << "': prior junction layer from '" << request.source << "' ("
                << request.junctions.size() << " junctions, " << request.corridors.size() << " corridors)";
  reply.junctions = static_cast<uint32_t>(request.junctions.size());
  reply.corridors = static_cast<uint32_t>(request.corridors.size());
  return reply;
}

}  // namespace placegraph::daemon
