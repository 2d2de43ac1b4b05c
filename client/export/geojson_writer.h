// The map as a Nav2 route server graph file (GeoJSON, nav2_route's GeoJsonGraphFileLoader):
// `placegraph export --format geojson` writes it, and Nav2 loads it unchanged.
#ifndef PLACEGRAPH_CLIENT_EXPORT_GEOJSON_WRITER_H_
#define PLACEGRAPH_CLIENT_EXPORT_GEOJSON_WRITER_H_

#include <string>

#include "client/export/export_graph.h"
#include "service/core/status.h"

namespace placegraph::exporting {

// A FeatureCollection ("name", a "crs" as Nav2's sample graphs name theirs) with one Point
// feature per node (properties "id", "frame": "map", "metadata": what the node is) and, per
// edge, two MultiLineString features, one per direction (Nav2's edges are directed; properties
// "id", "startid", "endid", "cost": the length in metres, "overridable": true, "metadata").
// Coordinates are [x, y] in the map frame, metres. Ids are Nav2's, unique over nodes and edges
// together (as its loader asks): nodes 0..N-1 in the graph's order, then edge i's two directions
// N + 2i and N + 2i + 1; the map's own ids are in each feature's metadata. kInvalidArgument when
// the ids would not fit the loader's unsigned int.
Result<std::string> WriteNav2GeoJson(const ExportGraph& graph);

}  // namespace placegraph::exporting

#endif  // PLACEGRAPH_CLIENT_EXPORT_GEOJSON_WRITER_H_
