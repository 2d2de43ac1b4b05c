#include "client/export/dot_writer.h"

#include <cstdio>

namespace placegraph::exporting {
namespace {

constexpr double kPointsPerMetre = 72.0;

// Text for inside a DOT quoted string: quotes and backslashes escaped, control characters dropped.
std::string Escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out;
}

std::string Quoted(const std::string& text) { return "\"" + Escaped(text) + "\""; }

std::string NodeName(const ExportNode& node) {
  return (node.kind == core::NodeKind::kPlace ? "p" : "j") + std::to_string(node.id);
}

std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

}  // namespace

std::string WriteDot(const ExportGraph& g) {
  std::string out = "graph " + Quoted("placegraph map " + g.map_id) + " {\n";
  out += "  node [fontsize=10];\n  edge [fontsize=8];\n";
  for (const ExportNode& n : g.nodes) {
    const bool place = n.kind == core::NodeKind::kPlace;
    // Two lines: DOT's own \n escape between them.
    const std::string label = std::string(place ? "place " : "junction ") + std::to_string(n.id) + "\\n" +
                              Escaped(NodeCategory(n));
    out += "  " + NodeName(n) + " [label=\"" + label + "\", shape=" + (place ? "box" : "diamond") + ", pos=\"" +
           Fixed(n.x * kPointsPerMetre, 1) + "," + Fixed(n.y * kPointsPerMetre, 1) + "\"];\n";
  }
  for (const ExportEdge& e : g.edges) {
    std::string style = e.layer == ExportEdgeLayer::kCorridor     ? "bold"
                        : e.layer == ExportEdgeLayer::kMembership ? "dotted"
                                                                  : "solid";
    out += "  " + NodeName(g.nodes[e.from]) + " -- " + NodeName(g.nodes[e.to]) + " [label=\"" + Fixed(e.length_m, 1) +
           " m\", style=" + style + (e.blocked ? ", color=red" : "") + "];\n";
  }
  return out + "}\n";
}

}  // namespace placegraph::exporting
