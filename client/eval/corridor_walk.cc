#include "client/eval/corridor_walk.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace placegraph::eval {
namespace {

// The point `at` metres along `path`, and the index of the vertex after it.
std::pair<Eigen::Vector2d, size_t> PointAlong(const std::vector<Eigen::Vector2d>& path, double at) {
  for (size_t i = 1; i < path.size(); ++i) {
    const double step = (path[i] - path[i - 1]).norm();
    if (at <= step && step > 0) return {path[i - 1] + (at / step) * (path[i] - path[i - 1]), i};
    at -= step;
  }
  return {path.back(), path.size()};
}

double Length(const std::vector<Eigen::Vector2d>& path) {
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

double Heading(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.y(), d.x());
}

}  // namespace

Status CorridorWalkOptions::Validate() const {
  if (min_edges < 1 || max_edges < min_edges) return InvalidArgument("want 1 <= min_edges <= max_edges");
  if (!(start_inside_probability >= 0.0 && start_inside_probability <= 1.0)) {
    return InvalidArgument("start_inside_probability must be in [0, 1]");
  }
  if (!(min_start_fraction > 0.0 && min_start_fraction <= max_start_fraction && max_start_fraction < 1.0)) {
    return InvalidArgument("want 0 < min_start_fraction <= max_start_fraction < 1");
  }
  if (!(spacing_m > 0.0)) return InvalidArgument("spacing_m must be > 0");
  return Status::Ok();
}

Result<CorridorWalk> MakeCorridorWalk(const TrueCorridorGraph& graph, size_t start_node, const std::vector<size_t>& edges,
                                      bool starts_inside, double start_fraction, double spacing_m) {
  if (edges.empty()) return InvalidArgument("a walk drives at least one edge");
  CorridorWalk walk;
  walk.starts_inside = starts_inside;
  walk.spacing_m = spacing_m;
  walk.nodes.push_back(start_node);
  std::vector<Eigen::Vector2d> positions;
  for (size_t s = 0; s < edges.size(); ++s) {
    if (edges[s] >= graph.edges.size()) return InvalidArgument("edge " + std::to_string(edges[s]) + " is unknown");
    const TrueCorridorEdge& edge = graph.edges[edges[s]];
    const size_t here = walk.nodes.back();
    if (edge.a != here && edge.b != here) {
      return InvalidArgument("edge " + std::to_string(edges[s]) + " does not leave node " + std::to_string(here));
    }
    std::vector<Eigen::Vector2d> path = edge.path;
    if (edge.b == here) std::reverse(path.begin(), path.end());
    if (s == 0 && starts_inside) {
      const auto [start, next] = PointAlong(path, start_fraction * Length(path));
      std::vector<Eigen::Vector2d> rest{start};
      rest.insert(rest.end(), path.begin() + static_cast<std::ptrdiff_t>(std::min(next, path.size())), path.end());
      path = std::move(rest);
    }
    const double length = Length(path);
    if (s == 0) positions.push_back(path.front()), walk.poses.push_back({path.front(), 0, 0});
    for (double at = spacing_m; at < length - 1e-6; at += spacing_m) {
      positions.push_back(PointAlong(path, at).first);
      walk.poses.push_back({positions.back(), 0, s});
    }
    positions.push_back(path.back());
    walk.poses.push_back({path.back(), 0, s});
    walk.node_poses.push_back(walk.poses.size() - 1);
    walk.edges.push_back(edges[s]);
    walk.nodes.push_back(edge.a == here ? edge.b : edge.a);
  }
  // Headings over at least min_baseline_m of travel (the path runs cell by cell, and the step
  // into a node may be short): a node's pose faces the way the robot came in, others the way on.
  constexpr double kMinBaseline = 0.4;
  const size_t n = positions.size();
  for (size_t i = 0; i < n; ++i) {
    const bool at_node = std::find(walk.node_poses.begin(), walk.node_poses.end(), i) != walk.node_poses.end();
    size_t from = i, to = i;
    while (from > 0 && (positions[i] - positions[from]).norm() < kMinBaseline) --from;
    while (!at_node && to + 1 < n && (positions[to] - positions[i]).norm() < kMinBaseline) ++to;
    if (to != i) {
      walk.poses[i].yaw = Heading(positions[i], positions[to]);
    } else if (from != i) {
      walk.poses[i].yaw = Heading(positions[from], positions[i]);
    }
  }
  return walk;
}

Result<CorridorWalk> DrawCorridorWalk(const TrueCorridorGraph& graph, const CorridorWalkOptions& options, sim::Rng& rng) {
  if (Status s = options.Validate(); !s.ok()) return s;
  if (graph.edges.empty()) return FailedPrecondition("the corridor graph has no edge to drive");
  const int wanted = static_cast<int>(rng.UniformInt(options.min_edges, options.max_edges));
  const bool inside = rng.Bernoulli(options.start_inside_probability);
  size_t node = 0;
  std::vector<size_t> edges;
  if (inside) {
    const size_t e = static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(graph.edges.size()) - 1));
    node = rng.Bernoulli(0.5) ? graph.edges[e].a : graph.edges[e].b;
    edges.push_back(e);
  } else {
    std::vector<size_t> starts;
    for (size_t i = 0; i < graph.nodes.size(); ++i) {
      if (!graph.incident[i].empty()) starts.push_back(i);
    }
    node = starts[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(starts.size()) - 1))];
    const std::vector<size_t>& out = graph.incident[node];
    edges.push_back(out[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(out.size()) - 1))]);
  }
  size_t at = graph.edges[edges[0]].a == node ? graph.edges[edges[0]].b : graph.edges[edges[0]].a;
  while (static_cast<int>(edges.size()) < wanted) {
    std::vector<size_t> onward;
    for (const size_t e : graph.incident[at]) {
      if (e != edges.back()) onward.push_back(e);
    }
    if (onward.empty()) break;  // a dead end: the robot stops there
    const size_t e = onward[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(onward.size()) - 1))];
    edges.push_back(e);
    at = graph.edges[e].a == at ? graph.edges[e].b : graph.edges[e].a;
  }
  const double fraction = rng.Uniform(options.min_start_fraction, options.max_start_fraction);
  return MakeCorridorWalk(graph, node, edges, inside, fraction, options.spacing_m);
}

}  // namespace placegraph::eval
