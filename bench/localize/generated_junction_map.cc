#include "bench/localize/generated_junction_map.h"

#include <cmath>
#include <random>

namespace placegraph::bench {

GeneratedJunctionLayer MakeJunctionLayer(size_t junctions, uint64_t seed) {
  const size_t side = static_cast<size_t>(std::ceil(std::sqrt(static_cast<double>(junctions))));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> width(4, 20), jitter(-0.4, 0.4), unit(0, 1);
  // Column x and row y positions: cumulative random widths.
  std::vector<double> xs(side), ys(side);
  for (size_t i = 1; i < side; ++i) xs[i] = xs[i - 1] + width(rng), ys[i] = ys[i - 1] + width(rng);
  struct Corridor { uint32_t a, b; };
  std::vector<Corridor> corridors;
  std::vector<int> degree(side * side, 0);
  for (size_t r = 0; r < side; ++r) {
    for (size_t c = 0; c < side; ++c) {
      const uint32_t i = static_cast<uint32_t>(r * side + c);
      // The first row and column keep their corridors so the floor stays connected.
      if (c + 1 < side && (r == 0 || unit(rng) > 0.1)) corridors.push_back({i, i + 1});
      if (r + 1 < side && (c == 0 || unit(rng) > 0.1)) corridors.push_back({i, static_cast<uint32_t>(i + side)});
    }
  }
  for (const Corridor& k : corridors) ++degree[k.a], ++degree[k.b];
  GeneratedJunctionLayer layer;
  for (size_t i = 0; i < side * side; ++i) {
    core::JunctionInfo j;
    j.junction_id = i + 1;
    const int d = degree[i];
    j.type = d <= 1 ? core::JunctionType::kEnd : d == 2 ? core::JunctionType::kL : d == 3 ? core::JunctionType::kT : core::JunctionType::kCross;
    j.x = xs[i % side] + jitter(rng);
    j.y = ys[i / side] + jitter(rng);
    layer.junctions.push_back(j);
  }
  for (size_t e = 0; e < corridors.size(); ++e) {
    const core::JunctionInfo &a = layer.junctions[corridors[e].a], &b = layer.junctions[corridors[e].b];
    core::CorridorEdgeInfo edge;
    edge.edge_id = e + 1;
    edge.from_id = a.junction_id;
    edge.to_id = b.junction_id;
    edge.length_m = std::hypot(b.x - a.x, b.y - a.y) * (1 + 0.03 * unit(rng));
    layer.edges.push_back(edge);
    for (int n = static_cast<int>(unit(rng) * 7); n > 0; --n) {
      core::EdgeObject o;
      o.object_id = layer.objects.size() + 1;
      o.edge_id = edge.edge_id;
      o.class_id = static_cast<uint16_t>(1 + static_cast<int>(unit(rng) * kGeneratedObjectClasses) % kGeneratedObjectClasses);
      o.reference_junction = edge.from_id;
      o.d_n_m = unit(rng) * edge.length_m;
      o.d_e_m = unit(rng) < 0.5 ? -1.5 : 1.5;
      const double v = unit(rng);
      o.visibility = v < 0.7 ? 0 : v < 0.85 ? 1 : -1;
      o.observations = 1;
      layer.objects.push_back(o);
    }
  }
  return layer;
}

}  // namespace placegraph::bench
