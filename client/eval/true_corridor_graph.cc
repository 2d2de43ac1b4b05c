#include "client/eval/true_corridor_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <utility>

#include "client/sim/wall_distance.h"

namespace placegraph::eval {
namespace {

constexpr size_t kNoOwner = std::numeric_limits<size_t>::max();

struct Contact {
  double cost = std::numeric_limits<double>::infinity();
  size_t from = 0, to = 0;  // neighbouring cells, `from` owned by the lower node
};

}  // namespace

Status TrueCorridorGraphOptions::Validate() const {
  if (!(clearance_m >= 0.0)) return InvalidArgument("clearance_m must be >= 0");
  if (!(centre_pull_m > 0.0) || !(snap_radius_m > 0.0)) return InvalidArgument("centre_pull_m and snap_radius_m must be > 0");
  if (!(centre_weight >= 0.0)) return InvalidArgument("centre_weight must be >= 0");
  return Status::Ok();
}

Result<TrueCorridorGraph> BuildTrueCorridorGraph(const sim::World& world, const std::vector<JunctionPoint>& junctions,
                                                 const std::vector<uint32_t>& corridor_labels,
                                                 const TrueCorridorGraphOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  const sim::GridGeometry& g = world.grid.geometry();
  const std::vector<float> wall = sim::WallDistance(world.grid);
  std::vector<uint8_t> drivable(g.num_cells(), 0);
  for (size_t i = 0; i < g.num_cells(); ++i) {
    const sim::CellIndex c = g.CellAt(i);
    const uint32_t label = world.labels.LabelAt(c);
    const bool corridor = label == 0 || std::find(corridor_labels.begin(), corridor_labels.end(), label) != corridor_labels.end();
    drivable[i] = world.grid.IsFree(c) && corridor && wall[i] >= options.clearance_m ? 1 : 0;
  }
  // A step near a wall costs more, so the cheapest path runs down the corridor's middle.
  auto step_cost = [&](size_t to, double length) {
    const double near = std::max(0.0, 1.0 - static_cast<double>(wall[to]) / options.centre_pull_m);
    return length * (1.0 + options.centre_weight * near);
  };

  TrueCorridorGraph graph;
  graph.nodes = junctions;
  graph.incident.resize(junctions.size());
  std::vector<double> cost(g.num_cells(), std::numeric_limits<double>::infinity());
  std::vector<size_t> owner(g.num_cells(), kNoOwner), parent(g.num_cells(), kNoOwner);
  using Entry = std::pair<double, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const int snap = static_cast<int>(std::ceil(options.snap_radius_m / g.resolution));
  for (size_t n = 0; n < junctions.size(); ++n) {
    const sim::CellIndex centre = g.WorldToCell(junctions[n].position);
    size_t best = kNoOwner;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int dy = -snap; dy <= snap; ++dy) {
      for (int dx = -snap; dx <= snap; ++dx) {
        const sim::CellIndex c{centre.x + dx, centre.y + dy};
        if (!g.Contains(c) || drivable[g.Index(c)] == 0) continue;
        const double d2 = dx * dx + dy * dy;
        if (d2 <= snap * snap && d2 < best_d2) best_d2 = d2, best = g.Index(c);
      }
    }
    if (best == kNoOwner || owner[best] != kNoOwner) continue;
    cost[best] = 0;
    owner[best] = n;
    open.emplace(0.0, best);
  }
  while (!open.empty()) {
    const auto [c_cost, index] = open.top();
    open.pop();
    if (c_cost > cost[index]) continue;
    const sim::CellIndex c = g.CellAt(index);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const sim::CellIndex n{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !g.Contains(n) || drivable[g.Index(n)] == 0) continue;
        const size_t ni = g.Index(n);
        const double next = c_cost + step_cost(ni, g.resolution * std::hypot(dx, dy));
        if (next < cost[ni]) {
          cost[ni] = next;
          owner[ni] = owner[index];
          parent[ni] = index;
          open.emplace(next, ni);
        }
      }
    }
  }

  // The cheapest contact between each pair of touching regions.
  std::map<std::pair<size_t, size_t>, Contact> contacts;
  for (size_t index = 0; index < g.num_cells(); ++index) {
    if (owner[index] == kNoOwner) continue;
    const sim::CellIndex c = g.CellAt(index);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const sim::CellIndex n{c.x + dx, c.y + dy};
        if (!g.Contains(n)) continue;
        const size_t ni = g.Index(n);
        if (owner[ni] == kNoOwner || owner[ni] <= owner[index]) continue;
        const double total = cost[index] + cost[ni] + step_cost(ni, g.resolution * std::hypot(dx, dy));
        Contact& best = contacts[{owner[index], owner[ni]}];
        if (total < best.cost) best = {total, index, ni};
      }
    }
  }
  for (const auto& [pair, contact] : contacts) {
    TrueCorridorEdge edge;
    edge.a = pair.first;
    edge.b = pair.second;
    std::vector<Eigen::Vector2d> to_a;
    for (size_t i = contact.from; i != kNoOwner; i = parent[i]) to_a.push_back(g.CellToWorld(g.CellAt(i)));
    edge.path.push_back(junctions[edge.a].position);
    edge.path.insert(edge.path.end(), to_a.rbegin(), to_a.rend());
    for (size_t i = contact.to; i != kNoOwner; i = parent[i]) edge.path.push_back(g.CellToWorld(g.CellAt(i)));
    edge.path.push_back(junctions[edge.b].position);
    for (size_t i = 1; i < edge.path.size(); ++i) edge.length_m += (edge.path[i] - edge.path[i - 1]).norm();
    graph.incident[edge.a].push_back(graph.edges.size());
    graph.incident[edge.b].push_back(graph.edges.size());
    graph.edges.push_back(std::move(edge));
  }
  return graph;
}

}  // namespace placegraph::eval
