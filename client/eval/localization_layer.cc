#include "client/eval/localization_layer.h"

#include <numbers>
#include <algorithm>
#include <cmath>

#include "client/sim/visibility.h"
#include "client/snapshot_transfer.h"
#include "service/core/junction_graph.h"
#include "service/snapshot/snapshot_codec.h"

namespace placegraph::eval {
namespace {

double HeadingDifference(double a, double b) { return std::remainder(a - b, 2.0 * std::numbers::pi); }

// The heading of `path` over its first (or, from the end, last) `span_m`.
double EndHeading(const std::vector<Eigen::Vector2d>& path, bool at_start, double span_m) {
  const size_t n = path.size();
  const Eigen::Vector2d end = at_start ? path.front() : path.back();
  Eigen::Vector2d other = at_start ? path.back() : path.front();
  for (size_t k = 1; k < n; ++k) {
    const Eigen::Vector2d& p = at_start ? path[k] : path[n - 1 - k];
    if ((p - end).norm() >= span_m) {
      other = p;
      break;
    }
  }
  const Eigen::Vector2d d = at_start ? Eigen::Vector2d(other - end) : Eigen::Vector2d(end - other);
  return std::atan2(d.y(), d.x());
}

}  // namespace

Result<LocalizationLayer> ReadDaemonLocalizationLayer(Client& client, const std::string& map_id) {
  auto reply = client.GetJunctions(map_id);
  if (!reply.ok()) return reply.status();
  if (!reply->status.ok()) return reply->status;
  if (reply->junctions.size() < reply->junction_count || reply->edges.size() < reply->edge_count) {
    return FailedPrecondition("map '" + map_id + "' has more junctions or edges than one reply lists");
  }
  LocalizationLayer layer{std::move(reply->junctions), std::move(reply->edges), {}};
  auto bytes = FetchMapSnapshot(client, map_id);
  if (!bytes.ok()) return bytes.status();
  auto snapshot = snapshot::DecodeSnapshot(*bytes);
  if (!snapshot.ok()) return snapshot.status();
  for (const snapshot::EdgeObject& o : snapshot->edge_objects) {
    // The snapshot names corridor edges as stored; the layer by their own id.
    const uint64_t edge = o.edge_id >= core::kCorridorEdgeIdBase ? o.edge_id - core::kCorridorEdgeIdBase : o.edge_id;
    layer.objects.push_back(
        {o.object_id, edge, o.class_id, o.reference_node, o.d_n, o.d_e, o.visibility, o.observations, o.missed_passes});
  }
  return layer;
}

LocalizationLayer TrueLocalizationLayer(const TrueCorridorGraph& graph, const sim::World& world,
                                        const std::vector<sim::PlacedObject>& objects, double lateral_m) {
  LocalizationLayer layer;
  for (size_t i = 0; i < graph.nodes.size(); ++i) {
    core::JunctionInfo j;
    j.junction_id = i + 1;
    j.type = graph.nodes[i].type;
    j.x = graph.nodes[i].position.x();
    j.y = graph.nodes[i].position.y();
    j.observations = 1;
    layer.junctions.push_back(j);
  }
  uint64_t object_id = 0;
  for (size_t e = 0; e < graph.edges.size(); ++e) {
    const TrueCorridorEdge& edge = graph.edges[e];
    core::CorridorEdgeInfo info;
    info.edge_id = e + 1;
    info.from_id = edge.a + 1;
    info.to_id = edge.b + 1;
    info.length_m = edge.length_m;
    info.heading_change_rad = HeadingDifference(EndHeading(edge.path, false, 1.5), EndHeading(edge.path, true, 1.5));
    info.traversals = 1;
    layer.edges.push_back(info);
    const Eigen::Vector2d origin = graph.nodes[edge.a].position;
    Eigen::Vector2d axis = graph.nodes[edge.b].position - origin;
    const double length = axis.norm();
    if (length < 1e-9) continue;
    axis /= length;
    for (const sim::PlacedObject& o : objects) {
      const Eigen::Vector2d v = o.position - origin;
      const double d_n = v.dot(axis), d_e = axis.x() * v.y() - axis.y() * v.x();
      if (std::abs(d_e) > lateral_m || d_n < -1.0 || d_n > length + 1.0) continue;
      const sim::CellIndex cell = world.grid.WorldToCell(o.position);
      bool seen = false;
      for (size_t k = 0; k < edge.path.size() && !seen; k += 10) {  // path cells are 5 cm apart
        const Eigen::Vector2d& p = edge.path[k];
        seen = (p - o.position).norm() <= lateral_m + 1.0 && sim::LineOfSight(world.grid, world.grid.WorldToCell(p), cell);
      }
      if (!seen) continue;
      layer.objects.push_back({++object_id, info.edge_id, o.class_id, info.from_id, d_n, d_e, 0, 1, 0});
    }
  }
  return layer;
}

}  // namespace placegraph::eval
