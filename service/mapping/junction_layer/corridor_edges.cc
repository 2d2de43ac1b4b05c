#include "service/mapping/junction_layer/corridor_edges.h"

#include <algorithm>

#include "service/mapping/junction_layer/heading.h"

namespace placegraph::mapping::junction_layer {
namespace {

using Kind = core::JunctionChange::Kind;

}  // namespace

void CorridorEdges::Accumulate(core::CorridorEdge& edge, uint32_t traversals, double length_m,
                               double heading_change_rad) {
  const double weight = static_cast<double>(traversals) / (edge.traversals + traversals);
  edge.length_m += (length_m - edge.length_m) * weight;
  edge.heading_change_rad += HeadingDifference(heading_change_rad, edge.heading_change_rad) * weight;
  edge.heading_change_rad = HeadingDifference(edge.heading_change_rad, 0);
  edge.traversals += traversals;
}

uint64_t CorridorEdges::Traverse(uint64_t from, uint64_t to, double length_m, double heading_change_rad,
                                 std::optional<double> seconds, std::vector<core::JunctionChange>& changes) {
  if (from == to) return 0;
  if (from > to) {
    std::swap(from, to);
    heading_change_rad = -heading_change_rad;
  }
  auto [it, inserted] = by_ends_.emplace(std::make_pair(from, to), next_id_);
  if (inserted) {
    edges_[next_id_] = {next_id_, from, to, 0.0, 0.0, 0};
    ++next_id_;
  }
  Accumulate(edges_.at(it->second), 1, length_m, heading_change_rad);
  if (seconds) {
    core::TraversalTimes& times = times_[it->second];
    times.edge_id = it->second;
    times.Add(*seconds);
  }
  changes.push_back({inserted ? Kind::kEdgeCreated : Kind::kEdgeUpdated, it->second, 0});
  return it->second;
}

const core::TraversalTimes* CorridorEdges::TimesOf(uint64_t id) const {
  auto it = times_.find(id);
  return it == times_.end() ? nullptr : &it->second;
}

void CorridorEdges::RemoveJunction(uint64_t id, std::vector<core::JunctionChange>& changes) {
  for (auto it = edges_.begin(); it != edges_.end();) {
    if (it->second.from != id && it->second.to != id) {
      ++it;
      continue;
    }
    by_ends_.erase({it->second.from, it->second.to});
    changes.push_back({Kind::kEdgeRemoved, it->first, 0});
    times_.erase(it->first);
    it = edges_.erase(it);
  }
}

void CorridorEdges::MergeJunction(uint64_t from, uint64_t into, std::vector<core::JunctionChange>& changes) {
  std::vector<core::CorridorEdge> moved;
  for (auto it = edges_.begin(); it != edges_.end();) {
    if (it->second.from != from && it->second.to != from) {
      ++it;
      continue;
    }
    moved.push_back(it->second);
    by_ends_.erase({it->second.from, it->second.to});
    it = edges_.erase(it);
  }
  for (core::CorridorEdge edge : moved) {
    uint64_t a = edge.from == from ? into : edge.from;
    uint64_t b = edge.to == from ? into : edge.to;
    if (a == b) {  // it joined the two merged junctions
      changes.push_back({Kind::kEdgeRemoved, edge.id, 0});
      times_.erase(edge.id);
      continue;
    }
    double heading = edge.heading_change_rad;
    if (a > b) {
      std::swap(a, b);
      heading = -heading;
    }
    auto twin = by_ends_.find({a, b});
    if (twin != by_ends_.end()) {
      Accumulate(edges_.at(twin->second), edge.traversals, edge.length_m, heading);
      if (auto timed = times_.find(edge.id); timed != times_.end()) {
        core::TraversalTimes& into_times = times_[twin->second];
        into_times.edge_id = twin->second;
        into_times.AddAll(timed->second);
        times_.erase(edge.id);
      }
      changes.push_back({Kind::kEdgeRemoved, edge.id, 0});
      changes.push_back({Kind::kEdgeUpdated, twin->second, 0});
      continue;
    }
    edge.from = a;
    edge.to = b;
    edge.heading_change_rad = heading;
    edges_[edge.id] = edge;
    by_ends_[{a, b}] = edge.id;
    changes.push_back({Kind::kEdgeUpdated, edge.id, 0});
  }
}

}  // namespace placegraph::mapping::junction_layer
