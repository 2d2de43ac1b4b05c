#include "client/export/geojson_writer.h"

#include <cstdint>
#include <limits>

#include "client/cli/json_writer.h"
#include "service/core/coco_classes.h"
#include "service/core/junction_graph.h"

namespace placegraph::exporting {
namespace {

using cli::JsonWriter;

// The metadata of a node: what it is in the map, under Nav2's "metadata" key.
void NodeMetadata(const ExportNode& node, JsonWriter& w) {
  w.Key("metadata").BeginObject();
  if (node.kind == core::NodeKind::kJunction) {
    const core::JunctionInfo& j = *node.junction;
    w.Field("kind", "junction")
        .Field("junction_id", j.junction_id)
        .Field("category", NodeCategory(node))
        .Field("junction_type", std::string(core::JunctionTypeName(j.type)))
        .Field("observations", j.observations)
        .Field("place_id", j.place_id);
  } else {
    const core::PlaceInfo& p = *node.place;
    w.Field("kind", "place")
        .Field("place_id", p.place_id)
        .Field("category", NodeCategory(node))
        .Field("keyframes", p.keyframes)
        .Key("min_x").Real(p.min_x)
        .Key("min_y").Real(p.min_y)
        .Key("max_x").Real(p.max_x)
        .Key("max_y").Real(p.max_y);
    w.Key("objects").BeginObject();  // class name -> count, by class id
    for (const core::ObjectCount& o : p.objects) {
      w.Field(o.class_id < core::kNumCocoClasses ? core::kCocoClassNames[o.class_id] : "unknown", o.count);
    }
    w.EndObject();
    w.Key("robots").BeginArray();
    for (const std::string& r : p.robots) w.String(r);
    w.EndArray();
  }
  w.EndObject();
}

std::string NodeFeature(const ExportNode& node, uint64_t id) {
  JsonWriter w;
  w.BeginObject().Field("type", "Feature");
  w.Key("geometry").BeginObject().Field("type", "Point");
  w.Key("coordinates").BeginArray().Real(node.x).Real(node.y).EndArray().EndObject();
  w.Key("properties").BeginObject().Field("id", id).Field("frame", "map");
  NodeMetadata(node, w);
  w.EndObject().EndObject();
  return w.str();
}

const char* LayerName(ExportEdgeLayer layer) {
  switch (layer) {
    case ExportEdgeLayer::kPlace: return "place";
    case ExportEdgeLayer::kCorridor: return "junction";
    case ExportEdgeLayer::kMembership: return "membership";
  }
  return "place";
}

std::string EdgeFeature(const ExportGraph& g, const ExportEdge& e, uint64_t id, size_t start, size_t end) {
  const ExportNode& a = g.nodes[start];
  const ExportNode& b = g.nodes[end];
  JsonWriter w;
  w.BeginObject().Field("type", "Feature");
  w.Key("geometry").BeginObject().Field("type", "MultiLineString");
  w.Key("coordinates").BeginArray().BeginArray();
  w.BeginArray().Real(a.x).Real(a.y).EndArray();
  w.BeginArray().Real(b.x).Real(b.y).EndArray();
  w.EndArray().EndArray().EndObject();
  w.Key("properties").BeginObject();
  w.Field("id", id).Field("startid", uint64_t{start}).Field("endid", uint64_t{end});
  w.Key("cost").Real(e.length_m).Field("overridable", true);
  w.Key("metadata").BeginObject();
  w.Field("layer", LayerName(e.layer))
      .Field("kind", e.kind)
      .Field("edge_id", e.id)
      .Key("length_m").Real(e.length_m)
      .Field("traversals", e.traversals)
      .Field("blocked", e.blocked);
  // Only where there is something to say, so maps without notes export as before.
  if (!e.blocked_reason.empty()) w.Field("blocked_reason", e.blocked_reason);
  if (!e.restricted_for.empty()) w.Field("restricted_for", e.restricted_for);
  if (e.times) {
    w.Field("timed_traversals", e.times->count);
    w.Key("traversal_mean_s").Real(e.times->mean_s);
    w.Key("traversal_stddev_s").Real(e.times->stddev_s);
  }
  w.EndObject().EndObject().EndObject();
  return w.str();
}

}  // namespace

Result<std::string> WriteNav2GeoJson(const ExportGraph& g) {
  const uint64_t ids = g.nodes.size() + 2 * uint64_t{g.edges.size()};
  if (ids > std::numeric_limits<uint32_t>::max()) {
    return InvalidArgument("a graph of " + std::to_string(ids) + " Nav2 ids does not fit Nav2's unsigned int ids");
  }
  JsonWriter name;
  name.String("placegraph map " + g.map_id);
  std::string out = "{\"type\": \"FeatureCollection\", \"name\": " + name.str() +
                    ",\n \"crs\": {\"type\": \"name\", \"properties\": {\"name\": \"urn:ogc:def:crs:EPSG::3857\"}},\n"
                    " \"features\": [";
  const char* separator = "\n  ";
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    out += separator + NodeFeature(g.nodes[i], i);
    separator = ",\n  ";
  }
  for (size_t i = 0; i < g.edges.size(); ++i) {
    const ExportEdge& e = g.edges[i];
    const uint64_t id = g.nodes.size() + 2 * uint64_t{i};
    out += separator + EdgeFeature(g, e, id, e.from, e.to);
    separator = ",\n  ";
    out += separator + EdgeFeature(g, e, id + 1, e.to, e.from);
  }
  out += "\n]}\n";
  return out;
}

}  // namespace placegraph::exporting
