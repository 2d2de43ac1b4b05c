#include "service/mapping/localization/edge_localizability.h"

#include <algorithm>

#include "service/mapping/localization/path_localizer.h"

namespace placegraph::mapping::localization {

double TraversalSeparation(const LocalizationMap& map, uint32_t directed_edge, const PathLocalizerOptions& options) {
  const DirectedEdge& e = map.edges()[directed_edge];
  // The observation a robot with a perfect detector makes driving the edge from node to node.
  core::LocalizeRequest request;
  request.first_node_detected = true;
  request.first_junction = map.type_at(e.from);
  core::ObservedStep step;
  step.junction = map.type_at(e.to);
  step.travelled_m = static_cast<float>(e.length_m);
  for (const PlacedObject& o : map.objects(directed_edge)) {
    core::ObservedObject seen;
    seen.class_id = o.class_id;
    seen.d_n_m = static_cast<float>(o.d_n_m);
    step.objects.push_back(seen);
  }
  request.steps.push_back(std::move(step));
  request.max_hypotheses = 2;
  const core::LocalizeReply reply = LocalizePath(map, request, options);
  if (!reply.status.ok() || reply.hypotheses.empty()) return 0.0;
  const uint64_t from = map.junctions()[e.from].id, to = map.junctions()[e.to].id;
  auto is_true = [&](const core::PathHypothesis& h) {
    return h.edge_id == e.edge_id && h.junction_ids.size() == 2 && h.junction_ids[0] == from &&
           h.junction_ids[1] == to;
  };
  const core::PathHypothesis& best = reply.hypotheses[0];
  if (!is_true(best) || best.weight <= 0.0) return 0.0;
  const double other = reply.hypotheses.size() > 1 ? reply.hypotheses[1].weight : 0.0;
  return std::clamp((best.weight - other) / best.weight, 0.0, 1.0);
}

std::unordered_map<uint64_t, double> EdgeSeparations(const LocalizationMap& map, const PathLocalizerOptions& options) {
  std::unordered_map<uint64_t, double> separations;
  for (uint32_t d = 0; d < map.edges().size(); d += 2) {
    const double s = std::min(TraversalSeparation(map, d, options), TraversalSeparation(map, Reverse(d), options));
    separations[map.edges()[d].edge_id] = s;
  }
  return separations;
}

}  // namespace placegraph::mapping::localization
