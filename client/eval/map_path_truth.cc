#include "client/eval/map_path_truth.h"

#include <algorithm>
#include <set>
#include <utility>

namespace placegraph::eval {

Result<std::vector<uint64_t>> MapJunctionsOfNodes(const TrueCorridorGraph& graph, const LocalizationLayer& layer,
                                                  const JunctionMapScorerOptions& scorer) {
  std::vector<JunctionPoint> built;
  for (const core::JunctionInfo& j : layer.junctions) built.push_back({j.type, Eigen::Vector2d(j.x, j.y)});
  auto score = ScoreJunctionMap(built, graph.nodes, scorer);
  if (!score.ok()) return score.status();
  std::vector<uint64_t> out(graph.nodes.size(), 0);
  for (const auto& [b, t] : score->matches) out[t] = layer.junctions[b].junction_id;
  return out;
}

std::string_view PathCounterpartName(PathCounterpart c) {
  switch (c) {
    case PathCounterpart::kFound: return "found";
    case PathCounterpart::kUnmatchedNode: return "unmatched_node";
    case PathCounterpart::kNoMapEdge: return "no_map_edge";
  }
  return "found";
}

MapPath MapPathOf(const CorridorWalk& walk, const std::vector<uint64_t>& map_junction_of_node,
                  const LocalizationLayer& layer) {
  MapPath path;
  for (const size_t node : walk.nodes) {
    const uint64_t id = node < map_junction_of_node.size() ? map_junction_of_node[node] : 0;
    if (id == 0) path.counterpart = PathCounterpart::kUnmatchedNode;
    path.junction_ids.push_back(id);
  }
  if (path.counterpart != PathCounterpart::kFound) return path;
  std::set<std::pair<uint64_t, uint64_t>> linked;
  for (const core::CorridorEdgeInfo& e : layer.edges) linked.insert(std::minmax(e.from_id, e.to_id));
  for (size_t i = 1; i < path.junction_ids.size(); ++i) {
    if (linked.count(std::minmax(path.junction_ids[i - 1], path.junction_ids[i])) == 0) {
      path.counterpart = PathCounterpart::kNoMapEdge;
    }
  }
  return path;
}

}  // namespace placegraph::eval
