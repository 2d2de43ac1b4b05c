// Small junction layers for the localization tests: junctions, edges and edge objects by value,
// and random maps (junctions on a jittered grid, corridors between neighbours, objects on them).
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_LOCALIZATION_MAP_FIXTURE_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_LOCALIZATION_MAP_FIXTURE_H_

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "service/core/queries.h"
#include "service/mapping/localization/localization_map.h"

namespace placegraph::mapping::localization::fixture {

struct Layer {
  std::vector<core::JunctionInfo> junctions;
  std::vector<core::CorridorEdgeInfo> edges;
  std::vector<core::EdgeObject> objects;

  LocalizationMap Map() const { return LocalizationMap(junctions, edges, objects); }

  void Junction(uint64_t id, core::JunctionType type, double x, double y) {
    core::JunctionInfo j;
    j.junction_id = id;
    j.type = type;
    j.x = x;
    j.y = y;
    junctions.push_back(j);
  }
  // Length: the straight line between the junctions unless given.
  void Edge(uint64_t id, uint64_t from, uint64_t to, double length_m = -1) {
    core::CorridorEdgeInfo e;
    e.edge_id = id;
    e.from_id = from;
    e.to_id = to;
    e.length_m = length_m;
    if (length_m < 0) {
      const core::JunctionInfo *a = nullptr, *b = nullptr;
      for (const auto& j : junctions) {
        if (j.junction_id == from) a = &j;
        if (j.junction_id == to) b = &j;
      }
      if (a && b) e.length_m = std::hypot(b->x - a->x, b->y - a->y);
    }
    edges.push_back(e);
  }
  void Object(uint64_t edge_id, uint64_t reference, uint16_t class_id, double d_n, double d_e = 0, int8_t visibility = 0) {
    core::EdgeObject o;
    o.object_id = objects.size() + 1;
    o.edge_id = edge_id;
    o.reference_junction = reference;
    o.class_id = class_id;
    o.d_n_m = d_n;
    o.d_e_m = d_e;
    o.visibility = visibility;
    objects.push_back(o);
  }
};

// 1 (T) -- 20 m east -> 2 (L) -- 10 m north -> 3 (End); a class-5 object 12 m along the first
// corridor, a class-6 object 4 m along the second.
inline Layer Corner() {
  Layer l;
  l.Junction(1, core::JunctionType::kT, 0, 0);
  l.Junction(2, core::JunctionType::kL, 20, 0);
  l.Junction(3, core::JunctionType::kEnd, 20, 10);
  l.Edge(1, 1, 2);
  l.Edge(2, 2, 3);
  l.Object(1, 1, 5, 12.0);
  l.Object(2, 2, 6, 4.0);
  return l;
}

// A side x side grid of junctions about 10 m apart (jittered), corridors between neighbours
// (some missing), types from the number of corridors, 0-4 objects of 3 classes per corridor.
inline Layer RandomLayer(int side, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-1.5, 1.5), unit(0, 1);
  Layer layer;
  auto id = [side](int r, int c) { return static_cast<uint64_t>(r * side + c + 1); };
  std::vector<int> degree(side * side, 0);
  struct Pair { int a, b; };
  std::vector<Pair> pairs;
  for (int r = 0; r < side; ++r) {
    for (int c = 0; c < side; ++c) {
      if (c + 1 < side && unit(rng) < 0.8) pairs.push_back({r * side + c, r * side + c + 1});
      if (r + 1 < side && unit(rng) < 0.8) pairs.push_back({r * side + c, (r + 1) * side + c});
    }
  }
  for (const Pair& p : pairs) ++degree[p.a], ++degree[p.b];
  for (int r = 0; r < side; ++r) {
    for (int c = 0; c < side; ++c) {
      const int d = degree[r * side + c];
      const core::JunctionType type = d <= 1 ? core::JunctionType::kEnd : d == 2 ? core::JunctionType::kL
                                      : d == 3 ? core::JunctionType::kT : core::JunctionType::kCross;
      layer.Junction(id(r, c), type, c * 10.0 + jitter(rng), r * 10.0 + jitter(rng));
    }
  }
  uint64_t edge_id = 1;
  for (const Pair& p : pairs) {
    const uint64_t from = p.a + 1, to = p.b + 1;
    layer.Edge(edge_id, from, to);
    const double length = layer.edges.back().length_m * (1 + 0.1 * unit(rng));
    layer.edges.back().length_m = length;
    for (int k = static_cast<int>(unit(rng) * 5); k > 0; --k) {
      const int8_t visibility = static_cast<int8_t>(static_cast<int>(unit(rng) * 3) - 1);
      layer.Object(edge_id, from, static_cast<uint16_t>(1 + unit(rng) * 3), unit(rng) * length, unit(rng) * 4 - 2, visibility);
    }
    ++edge_id;
  }
  return layer;
}

}  // namespace placegraph::mapping::localization::fixture

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_LOCALIZATION_MAP_FIXTURE_H_
