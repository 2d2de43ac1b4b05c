#include "service/mapping/localization/observation_noise.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace placegraph::mapping::localization {

void AddObservationNoise(core::LocalizeRequest& request, const ObservationNoise& noise, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> unit(0, 1);
  auto metres = [&](std::mt19937_64& g) { return noise.length_sigma_m * normal(g); };
  auto radians = [&](std::mt19937_64& g) { return noise.turn_sigma_rad * normal(g); };
  auto mistaken = [&](core::JunctionType t) {
    if (t == core::JunctionType::kNone || unit(rng) >= noise.type_error) return t;
    const int offset = 1 + std::min(2, static_cast<int>(unit(rng) * 3));  // another of the types 1..4
    return static_cast<core::JunctionType>((static_cast<int>(t) - 1 + offset) % 4 + 1);
  };
  if (request.first_node_detected) request.first_junction = mistaken(request.first_junction);
  for (core::ObservedStep& s : request.steps) {
    s.travelled_m = static_cast<float>(std::max(0.0, s.travelled_m + metres(rng)));
    s.turn_rad = static_cast<float>(s.turn_rad + radians(rng));
    s.junction = mistaken(s.junction);
    std::vector<core::ObservedObject> seen;
    for (core::ObservedObject o : s.objects) {
      if (unit(rng) < noise.missed_objects) continue;
      o.d_n_m = static_cast<float>(o.d_n_m + metres(rng));
      seen.push_back(o);
    }
    const size_t chances = std::max<size_t>(1, s.objects.size());
    for (size_t i = 0; i < chances; ++i) {
      if (unit(rng) >= noise.false_positives) continue;
      const auto c = static_cast<uint16_t>(1 + std::min<int>(noise.classes - 1, static_cast<int>(unit(rng) * noise.classes)));
      seen.push_back({c, 0.f, static_cast<float>(unit(rng) * s.travelled_m), 0});
    }
    s.objects = std::move(seen);
  }
}

}  // namespace placegraph::mapping::localization
