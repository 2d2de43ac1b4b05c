// Our file against what nav2_route's GeoJsonGraphFileLoader reads, field by field, parsed with
// the JSON library that loader uses (nlohmann/json).
#include "client/export/geojson_writer.h"

#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "service/snapshot/snapshot_test_data.h"

namespace placegraph::exporting {
namespace {

using Json = nlohmann::json;

Json Exported(const snapshot::MapSnapshot& s) {
  Result<std::string> text = WriteNav2GeoJson(BuildExportGraph(s));
  EXPECT_TRUE(text.ok()) << text.status().ToString();
  return Json::parse(text.ok() ? *text : "{}");
}

bool IsNode(const Json& f) { return f["geometry"]["type"] == "Point"; }

TEST(WriteNav2GeoJson, IsAFeatureCollectionOfFeatures) {
  const Json doc = Exported(snapshot::TestSnapshot());
  EXPECT_EQ(doc["type"], "FeatureCollection");
  EXPECT_EQ(doc["name"], "placegraph map office");
  EXPECT_EQ(doc["crs"]["properties"]["name"], "urn:ogc:def:crs:EPSG::3857");  // as Nav2's sample graphs
  ASSERT_TRUE(doc["features"].is_array());
  for (const Json& f : doc["features"]) {
    EXPECT_EQ(f["type"], "Feature");
    EXPECT_TRUE(f["geometry"]["type"] == "Point" || f["geometry"]["type"] == "MultiLineString") << f.dump();
    EXPECT_TRUE(f["properties"].is_object());
  }
}

TEST(WriteNav2GeoJson, NodesAreWhatTheLoaderReads) {
  const Json doc = Exported(snapshot::TestSnapshot());
  std::vector<Json> nodes;
  for (const Json& f : doc["features"]) {
    if (IsNode(f)) nodes.push_back(f);
  }
  ASSERT_EQ(nodes.size(), 6u);  // the loader refuses a graph without nodes
  for (const Json& n : nodes) {
    // properties["id"] into an unsigned int; "frame" a string; coordinates[0], [1] as x, y.
    EXPECT_TRUE(n["properties"]["id"].is_number_unsigned());
    EXPECT_TRUE(n["properties"]["frame"].is_string());
    EXPECT_EQ(n["properties"]["frame"], "map");
    ASSERT_EQ(n["geometry"]["coordinates"].size(), 2u);
    EXPECT_TRUE(n["geometry"]["coordinates"][0].is_number_float());
    EXPECT_TRUE(n["properties"]["metadata"].is_object());
  }
  // Kitchen: place 1 at its centroid (x, y order), with its category and histogram.
  EXPECT_EQ(nodes[0]["geometry"]["coordinates"], Json::array({2.0, 3.0}));
  const Json& kitchen = nodes[0]["properties"]["metadata"];
  EXPECT_EQ(kitchen["kind"], "place");
  EXPECT_EQ(kitchen["place_id"], 1);
  EXPECT_EQ(kitchen["category"], "kitchen");
  EXPECT_EQ(kitchen["objects"]["refrigerator"], 2);
  // Junction 2 (T) at its position.
  EXPECT_EQ(nodes[4]["geometry"]["coordinates"], Json::array({8.0, 3.0}));
  EXPECT_EQ(nodes[4]["properties"]["metadata"]["junction_type"], "T");
}

TEST(WriteNav2GeoJson, EdgesAreWhatTheLoaderReads) {
  const Json doc = Exported(snapshot::TestSnapshot());
  std::set<uint64_t> node_ids, all_ids;
  std::vector<Json> edges;
  for (const Json& f : doc["features"]) {
    EXPECT_TRUE(all_ids.insert(f["properties"]["id"].get<uint64_t>()).second) << "id twice: " << f.dump();
    if (IsNode(f)) {
      node_ids.insert(f["properties"]["id"].get<uint64_t>());
    } else {
      edges.push_back(f);
    }
  }
  ASSERT_EQ(edges.size(), 12u);  // 6 edges, each both ways (Nav2's edges are directed)
  std::set<std::pair<uint64_t, uint64_t>> directed;
  for (const Json& e : edges) {
    const Json& p = e["properties"];
    for (const char* key : {"id", "startid", "endid"}) EXPECT_TRUE(p[key].is_number_unsigned()) << key;
    // startid and endid name nodes; the loader throws otherwise.
    EXPECT_TRUE(node_ids.contains(p["startid"].get<uint64_t>()));
    EXPECT_TRUE(node_ids.contains(p["endid"].get<uint64_t>()));
    EXPECT_TRUE(p["cost"].is_number_float());  // metadata and cost keep floats as floats
    EXPECT_TRUE(p["overridable"].is_boolean());
    EXPECT_TRUE(p["metadata"].is_object());
    for (const auto& item : p["metadata"].items()) {
      EXPECT_TRUE(item.value().is_primitive()) << item.key();  // numbers, booleans, strings convert
      EXPECT_FALSE(item.value().is_null()) << item.key();     // null would throw
    }
    directed.emplace(p["startid"].get<uint64_t>(), p["endid"].get<uint64_t>());
    ASSERT_EQ(e["geometry"]["coordinates"].size(), 1u);
    EXPECT_EQ(e["geometry"]["coordinates"][0].size(), 2u);
  }
  for (const auto& [a, b] : directed) EXPECT_TRUE(directed.contains({b, a})) << a << " -> " << b;
  // Place edge 1 (kitchen - corridor), first: its length, kind and map id in the metadata.
  const Json& first = edges[0]["properties"];
  EXPECT_EQ(first["startid"], 0);
  EXPECT_EQ(first["endid"], 1);
  EXPECT_EQ(first["cost"], 6.0);
  EXPECT_TRUE(first["metadata"]["length_m"].is_number_float());
  EXPECT_EQ(first["metadata"]["kind"], "TRAVERSED");
  EXPECT_EQ(first["metadata"]["layer"], "place");
  EXPECT_EQ(first["metadata"]["edge_id"], 1);
  EXPECT_EQ(edges[2]["properties"]["metadata"]["blocked"], true);
}

}  // namespace
}  // namespace placegraph::exporting
