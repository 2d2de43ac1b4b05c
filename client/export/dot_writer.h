// The map as a Graphviz graph (DOT): `placegraph export --format dot` writes it for `dot`,
// `neato -n` (nodes carry their map positions) and other Graphviz tools.
#ifndef PLACEGRAPH_CLIENT_EXPORT_DOT_WRITER_H_
#define PLACEGRAPH_CLIENT_EXPORT_DOT_WRITER_H_

#include <string>

#include "client/export/export_graph.h"

namespace placegraph::exporting {

// An undirected graph: places as boxes "p<id>", junctions as diamonds "j<id>", labelled with
// kind, id and category ("place 3\nkitchen", "junction 2\nT junction"), at pos "x,y" in points
// (72 per metre); edges labelled with their length ("6.0 m"), corridor edges bold, memberships
// dotted, blocked edges red. Nodes and edges in the graph's order, so one map gives one text.
std::string WriteDot(const ExportGraph& graph);

}  // namespace placegraph::exporting

#endif  // PLACEGRAPH_CLIENT_EXPORT_DOT_WRITER_H_
