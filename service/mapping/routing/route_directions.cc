#include "service/mapping/routing/route_directions.h"

#include <cmath>
#include <cstdio>

#include "service/core/junction_graph.h"

namespace placegraph::mapping::routing {
namespace {

std::string Metres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f m", m);
  return text;
}

}  // namespace

std::string TurnAt(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const RouteOptions& options) {
  const Eigen::Vector2d in = b - a, out = c - b;
  if (in.norm() < 1e-6 || out.norm() < 1e-6) return "go straight";
  const double angle = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
  if (std::abs(angle) >= options.u_turn_threshold_rad) return "turn around";
  if (angle >= options.turn_threshold_rad) return "turn left";
  if (angle <= -options.turn_threshold_rad) return "turn right";
  return "go straight";
}

std::string DescribeNode(const RouteGraph& graph, uint32_t index) {
  const RouteNode& n = graph.nodes()[index];
  const std::string id = std::to_string(n.ref.id);
  if (n.ref.kind == core::NodeKind::kJunction) {
    const core::JunctionType t = n.junction_type;
    if (t == core::JunctionType::kNone) return "junction " + id;
    if (t == core::JunctionType::kEnd) return "the dead end (junction " + id + ")";
    return std::string(core::JunctionTypeName(t)) + " junction " + id;
  }
  if (n.category == 0) return "place " + id;
  return "the " + graph.categories()[n.category] + " (place " + id + ")";
}

std::vector<core::RouteStep> Directions(const RouteGraph& graph, const SearchPath& path,
                                        const RouteOptions& options, size_t max_instruction) {
  std::vector<core::RouteStep> steps;
  const auto& nodes = graph.nodes();
  double since = 0;  // metres since the last instruction that said how far
  for (size_t i = 0; i < path.nodes.size(); ++i) {
    const RouteNode& n = nodes[path.nodes[i]];
    core::RouteStep step;
    step.kind = n.ref.kind;
    step.node_id = n.ref.id;
    step.x = n.position.x();
    step.y = n.position.y();
    if (i > 0) {
      const RouteEdge& e = graph.edges()[path.edges[i - 1]];
      step.length_m = e.length_m;
      step.edge_id = e.id;
      since += e.length_m;
    }
    const std::string name = DescribeNode(graph, path.nodes[i]);
    if (i == 0) {
      step.instruction = "start at " + name;
    } else if (i + 1 == path.nodes.size()) {
      step.instruction = Metres(since) + " to " + name;
    } else if (n.ref.kind == core::NodeKind::kJunction) {
      const std::string turn = TurnAt(nodes[path.nodes[i - 1]].position, n.position, nodes[path.nodes[i + 1]].position, options);
      step.instruction = "after " + Metres(since) + ", at " + name + " " + turn;
      since = 0;
    } else {
      step.instruction = Metres(since) + " through " + name;
      since = 0;
    }
    if (step.instruction.size() > max_instruction) {
      size_t cut = max_instruction;
      while (cut > 0 && (static_cast<unsigned char>(step.instruction[cut]) & 0xC0) == 0x80) --cut;  // UTF-8 boundary
      step.instruction.resize(cut);
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

}  // namespace placegraph::mapping::routing
