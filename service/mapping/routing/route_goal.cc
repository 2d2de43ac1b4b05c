#include "service/mapping/routing/route_goal.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "service/core/coco_classes.h"

namespace placegraph::mapping::routing {

std::string NodeName(NodeRef node) {
  return (node.kind == core::NodeKind::kJunction ? "junction:" : "place:") + std::to_string(node.id);
}

uint32_t SnapPose(const RouteGraph& graph, const Eigen::Vector2d& pose, const RouteOptions& options) {
  const auto& nodes = graph.nodes();
  uint32_t junction = kNoIndex, holder = kNoIndex, nearest = kNoIndex;
  double junction_d = options.junction_snap_radius_m, holder_d = std::numeric_limits<double>::infinity();
  double nearest_d = options.max_snap_distance_m;
  for (uint32_t i = 0; i < nodes.size(); ++i) {
    const RouteNode& n = nodes[i];
    if (!n.live) continue;
    const double d = (n.position - pose).norm();
    if (d <= nearest_d) nearest = i, nearest_d = d;
    if (n.ref.kind == core::NodeKind::kJunction) {
      if (d <= junction_d) junction = i, junction_d = d;
      continue;
    }
    if (n.extent.isEmpty() || d >= holder_d) continue;
    Eigen::AlignedBox2d padded = n.extent;
    padded.min().array() -= options.extent_margin_m;
    padded.max().array() += options.extent_margin_m;
    if (padded.contains(pose)) holder = i, holder_d = d;
  }
  if (junction != kNoIndex) return junction;
  if (holder != kNoIndex) return holder;
  return nearest;
}

ResolvedEnd ResolveEnd(const RouteGraph& graph, const RouteEnd& end, const RouteOptions& options) {
  ResolvedEnd out;
  auto fail = [&out](core::RouteError e, std::string m) {
    out.error = e;
    out.message = std::move(m);
    return out;
  };
  const auto& nodes = graph.nodes();
  switch (end.by) {
    case core::RouteEndKind::kNode:
      if (auto index = graph.IndexOf(end.node)) {
        out.nodes.push_back(*index);
        return out;
      }
      return fail(core::RouteError::kUnknownNode, "unknown node " + NodeName(end.node));
    case core::RouteEndKind::kPose: {
      if (!end.pose.allFinite()) return fail(core::RouteError::kBadPose, "pose is not finite");
      const uint32_t index = SnapPose(graph, end.pose, options);
      if (index == kNoIndex) {
        char text[96];
        std::snprintf(text, sizeof text, "no place or junction within %.1f m of pose (%.2f, %.2f)",
                      options.max_snap_distance_m, end.pose.x(), end.pose.y());
        return fail(core::RouteError::kBadPose, text);
      }
      out.nodes.push_back(index);
      return out;
    }
    case core::RouteEndKind::kCategory: {
      const auto category = graph.CategoryIndex(end.category);
      if (category) {
        for (uint32_t i = 0; i < nodes.size(); ++i) {
          if (nodes[i].live && nodes[i].category == *category) out.nodes.push_back(i);
        }
      }
      if (out.nodes.empty()) return fail(core::RouteError::kUnknownCategory, "no place of category '" + end.category + "'");
      return out;
    }
    case core::RouteEndKind::kObjectClass: {
      const std::string name = end.object_class < core::kNumCocoClasses
                                   ? std::string(core::kCocoClassNames[end.object_class])
                                   : "class " + std::to_string(end.object_class);
      if (end.object_class >= core::kObjectClassCount) return fail(core::RouteError::kUnknownClass, "unknown object " + name);
      for (uint32_t i = 0; i < nodes.size(); ++i) {
        if (nodes[i].live && nodes[i].ref.kind == core::NodeKind::kPlace && nodes[i].HasClass(end.object_class)) {
          out.nodes.push_back(i);
        }
      }
      if (out.nodes.empty()) return fail(core::RouteError::kUnknownClass, "no place where a " + name + " was seen");
      return out;
    }
  }
  return fail(core::RouteError::kBadRequest, "unknown end kind");
}

}  // namespace placegraph::mapping::routing
