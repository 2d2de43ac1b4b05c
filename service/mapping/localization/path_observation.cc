#include "service/mapping/localization/path_observation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace placegraph::mapping::localization {

PathTravel RandomTravel(const LocalizationMap& map, int steps, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  auto pick = [&](size_t n) { return std::min(n - 1, static_cast<size_t>(unit(rng) * n)); };
  PathTravel t;
  t.edges.push_back(static_cast<uint32_t>(pick(map.edges().size())));
  while (static_cast<int>(t.edges.size()) < steps) {
    const auto out = map.outgoing(map.edges()[t.edges.back()].to);
    t.edges.push_back(out[pick(out.size())]);
  }
  const double first = map.edges()[t.edges.front()].length_m, last = map.edges()[t.edges.back()].length_m;
  t.start_m = unit(rng) < 0.5 ? 0 : unit(rng) * 0.8 * first;
  t.end_m = unit(rng) < 0.5 ? last : (0.2 + unit(rng) * 0.8) * last;
  if (t.edges.size() == 1 && t.start_m > 0) t.end_m = last;  // a path needs a node
  return t;
}

core::LocalizeRequest ObservePath(const LocalizationMap& map, const PathTravel& travel) {
  core::LocalizeRequest request;
  request.first_node_detected = travel.start_m <= 0;
  const auto& edges = map.edges();
  if (request.first_node_detected) request.first_junction = map.type_at(edges[travel.edges.front()].from);
  for (size_t k = 0; k < travel.edges.size(); ++k) {
    const DirectedEdge& e = edges[travel.edges[k]];
    const bool last = k + 1 == travel.edges.size();
    const double begin = k == 0 ? std::max(0.0, travel.start_m) : 0.0;
    const double end = last ? std::min(travel.end_m, e.length_m) : e.length_m;
    const bool inside = last && end < e.length_m;
    core::ObservedStep step;
    step.junction = inside ? core::JunctionType::kNone : map.type_at(e.to);
    step.travelled_m = static_cast<float>(end - begin);
    if (!last) {
      const double turn = edges[travel.edges[k + 1]].heading_rad - e.heading_rad;
      step.turn_rad = static_cast<float>(std::remainder(turn, 2 * std::numbers::pi));
    }
    for (const PlacedObject& o : map.objects(travel.edges[k])) {
      if (k == 0 && o.d_n_m < begin) continue;  // behind the start: not seen
      if (inside && o.d_n_m > end) continue;    // not passed yet
      step.objects.push_back({o.class_id, 0.f, static_cast<float>(o.d_n_m - begin), 0});
    }
    request.steps.push_back(std::move(step));
  }
  return request;
}

}  // namespace placegraph::mapping::localization
