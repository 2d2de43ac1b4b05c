#include "service/mapping/localization/localization_map.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace placegraph::mapping::localization {
namespace {

bool KnownType(core::JunctionType t) { return static_cast<int>(t) < kJunctionTypeCount; }

}  // namespace

LocalizationMap::LocalizationMap(const std::vector<core::JunctionInfo>& junctions,
                                 const std::vector<core::CorridorEdgeInfo>& edges,
                                 const std::vector<core::EdgeObject>& objects) {
  std::unordered_map<uint64_t, uint32_t> junction_index;
  for (const core::JunctionInfo& j : junctions) {
    if (!std::isfinite(j.x) || !std::isfinite(j.y) || junction_index.count(j.junction_id)) continue;
    junction_index.emplace(j.junction_id, static_cast<uint32_t>(junctions_.size()));
    junctions_.push_back({j.junction_id, KnownType(j.type) ? j.type : core::JunctionType::kNone, j.x, j.y});
  }
  // Edge objects grouped by their edge, each placed in both travel directions below.
  std::unordered_map<uint64_t, std::vector<const core::EdgeObject*>> objects_of;
  for (const core::EdgeObject& o : objects) {
    if (std::isfinite(o.d_n_m)) objects_of[o.edge_id].push_back(&o);
  }
  std::vector<PlacedObject> forward, backward;
  for (const core::CorridorEdgeInfo& e : edges) {
    const auto a = junction_index.find(e.from_id), b = junction_index.find(e.to_id);
    if (a == junction_index.end() || b == junction_index.end() || a->second == b->second) continue;
    if (!(e.length_m > 0) || !std::isfinite(e.length_m)) continue;
    forward.clear();
    backward.clear();
    if (auto it = objects_of.find(e.edge_id); it != objects_of.end()) {
      for (const core::EdgeObject* o : it->second) {
        // d_n is measured from the reference junction; one given as the far end is turned round.
        const bool from_reference = o->reference_junction != e.to_id;
        if (o->reference_junction != e.from_id && o->reference_junction != e.to_id) continue;
        const double d_from = from_reference ? o->d_n_m : e.length_m - o->d_n_m;
        const bool away_ok = o->visibility != -1, towards_ok = o->visibility != 1;
        // Visibility is about the reference junction: "away" is from -> to when it is from_id.
        if (from_reference ? away_ok : towards_ok) forward.push_back({o->class_id, d_from});
        if (from_reference ? towards_ok : away_ok) backward.push_back({o->class_id, e.length_m - d_from});
      }
    }
    const MapJunction &ja = junctions_[a->second], &jb = junctions_[b->second];
    const double heading = std::atan2(jb.y - ja.y, jb.x - ja.x);
    for (int way = 0; way < 2; ++way) {
      std::vector<PlacedObject>& placed = way == 0 ? forward : backward;
      SortForCorrespondence(placed);
      DirectedEdge d;
      d.edge_id = e.edge_id;
      d.from = way == 0 ? a->second : b->second;
      d.to = way == 0 ? b->second : a->second;
      d.length_m = e.length_m;
      d.heading_rad = way == 0 ? heading : std::remainder(heading + std::numbers::pi, 2 * std::numbers::pi);
      d.objects_begin = static_cast<uint32_t>(objects_.size());
      objects_.insert(objects_.end(), placed.begin(), placed.end());
      d.objects_end = static_cast<uint32_t>(objects_.size());
      edges_.push_back(d);
    }
  }
  // Outgoing edges per junction, packed.
  out_begin_.assign(junctions_.size() + 1, 0);
  for (const DirectedEdge& d : edges_) ++out_begin_[d.from + 1];
  for (size_t j = 0; j < junctions_.size(); ++j) out_begin_[j + 1] += out_begin_[j];
  out_edges_.resize(edges_.size());
  std::vector<uint32_t> fill(out_begin_.begin(), out_begin_.end() - 1);
  for (uint32_t i = 0; i < edges_.size(); ++i) out_edges_[fill[edges_[i].from]++] = i;
  for (uint32_t i = 0; i < edges_.size(); ++i) {
    const int key = static_cast<int>(type_at(edges_[i].from)) * kJunctionTypeCount + static_cast<int>(type_at(edges_[i].to));
    by_types_[key].push_back(i);
  }
  for (auto& bucket : by_types_) {
    std::stable_sort(bucket.begin(), bucket.end(),
                     [this](uint32_t x, uint32_t y) { return edges_[x].length_m < edges_[y].length_m; });
  }
}

std::shared_ptr<const LocalizationMap> BuildLocalizationMap(const std::vector<core::JunctionInfo>& junctions,
                                                            const std::vector<core::CorridorEdgeInfo>& edges,
                                                            const std::vector<core::EdgeObject>& objects) {
  return std::make_shared<const LocalizationMap>(junctions, edges, objects);
}

size_t JunctionCount(const LocalizationMap& map) { return map.junctions().size(); }

}  // namespace placegraph::mapping::localization
