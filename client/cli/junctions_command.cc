// `placegraph junctions --map M`: a map's junctions (type, position, observations, place, origin)
// and the corridor edges between them (length, heading change, traversals, width). Junctions from
// the map's prior (placegraph import-grid) show as P<n> with origin prior, confirmed (a robot saw
// it as it is: listed under the observed junction's id) or contradicted (a robot saw another type).
//
// --objects also lists each corridor edge's objects (topological-localization-edge-weights §3
// sub-nodes: class, d_n from the edge's reference junction, d_e left positive, visibility flag,
// observations), read from the map's snapshot.
//
// --json prints one object:
//   {"map_id": "lab", "junctions": [{"id": 1, "type": "T", "x": 2.0, "y": 3.5, "observations": 9,
//    "place_id": 4}, ...], "edges": [{"id": 281474976710657, "from": 1, "to": 2, "length_m": 10.4,
//    "heading_change_deg": -90.0, "traversals": 3}, ...], "junction_count": 2, "edge_count": 1}
// and with --objects "edge_objects": [{"id": 3, "edge": 281474976710657, "class_id": 58,
//    "class": "potted plant", "reference": 1, "d_n_m": 4.1, "d_e_m": -1.2, "visibility": 1,
//    "observations": 2, "missed_passes": 0}, ...]
#include <cmath>
#include <numbers>
#include <string>

#include "client/cli/cell_format.h"
#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "client/cli/junction_layer_listing.h"
#include "client/cli/place_format.h"
#include "client/cli/table_printer.h"
#include "client/snapshot_transfer.h"
#include "service/core/junction_graph.h"
#include "service/snapshot/snapshot_codec.h"

namespace placegraph::cli {
namespace {

using Align = TablePrinter::Align;

double Degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

// Prior junctions and corridors (placegraph import-grid) show as "P<n>", the online layer's as numbers.
std::string JunctionLabel(uint64_t id) {
  return id > core::kPriorIdBase ? "P" + std::to_string(id - core::kPriorIdBase) : std::to_string(id);
}
std::string EdgeLabel(uint64_t id) {
  return id > core::kPriorIdBase && id < core::kCorridorEdgeIdBase ? "P" + std::to_string(id - core::kPriorIdBase)
                                                                    : std::to_string(id - core::kCorridorEdgeIdBase);
}

void PrintObjects(const std::vector<snapshot::EdgeObject>& objects, std::ostream& out) {
  if (objects.empty()) {
    out << "\nno edge objects yet\n";
    return;
  }
  out << "\n";
  TablePrinter table({{"EDGE", Align::kRight},
                      {"OBJECT", Align::kRight},
                      {"CLASS"},
                      {"REFERENCE", Align::kRight},
                      {"D_N (m)", Align::kRight},
                      {"D_E (m)", Align::kRight},
                      {"VISIBILITY", Align::kRight},
                      {"OBSERVATIONS", Align::kRight}});
  for (const snapshot::EdgeObject& o : objects) {
    table.AddRow({EdgeLabel(o.edge_id), std::to_string(o.object_id), ObjectClassName(o.class_id),
                  JunctionLabel(o.reference_node), FormatFixed(o.d_n, 2), FormatFixed(o.d_e, 2),
                  std::to_string(o.visibility), std::to_string(o.observations)});
  }
  table.Print(out);
}

void WriteObjects(const std::vector<snapshot::EdgeObject>& objects, JsonWriter& w) {
  w.Key("edge_objects").BeginArray();
  for (const snapshot::EdgeObject& o : objects) {
    w.BeginObject()
        .Field("id", o.object_id)
        .Field("edge", o.edge_id)
        .Field("class_id", static_cast<uint64_t>(o.class_id))
        .Field("class", ObjectClassName(o.class_id))
        .Field("reference", o.reference_node)
        .Field("d_n_m", o.d_n)
        .Field("d_e_m", o.d_e)
        .Field("visibility", static_cast<int>(o.visibility))
        .Field("observations", o.observations)
        .Field("missed_passes", o.missed_passes)
        .EndObject();
  }
  w.EndArray();
}

class JunctionsCommand : public QueryCommand<JunctionLayerListing> {
 public:
  std::string name() const override { return "junctions"; }
  std::string synopsis() const override { return "junctions --map M [--objects]"; }
  std::string summary() const override { return "a map's junctions (END/T/L/CROSS), corridor edges and their objects"; }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "map id (required)");
    flags->DefineBool("objects", "also each corridor edge's objects (class, d_n, d_e, visibility, observations)");
  }
  Status CheckArguments(const options::Flags& flags) const override {
    if (flags.GetString("map").empty()) return InvalidArgument("junctions needs --map");
    return Status::Ok();
  }
  Result<JunctionLayerListing> Query(Client& client, const options::Flags& flags) const override {
    JunctionLayerListing listing;
    Result<core::JunctionsReply> layer = client.GetJunctions(flags.GetString("map"));
    if (!layer.ok()) return layer.status();
    listing.status = layer->status;
    listing.layer = std::move(layer).value();
    if (!flags.GetBool("objects") || !listing.status.ok()) return listing;
    Result<std::string> bytes = FetchMapSnapshot(client, flags.GetString("map"));
    if (!bytes.ok()) return bytes.status();
    Result<snapshot::MapSnapshot> map = snapshot::DecodeSnapshot(*bytes);
    if (!map.ok()) return map.status();
    listing.with_objects = true;
    listing.objects = std::move(map->edge_objects);
    return listing;
  }

  void Print(const JunctionLayerListing& listing, const options::Flags& flags, bool json,
             std::ostream& out) const override {
    const core::JunctionsReply& reply = listing.layer;
    if (json) {
      JsonWriter w;
      w.BeginObject().Field("map_id", flags.GetString("map")).Key("junctions").BeginArray();
      for (const core::JunctionInfo& j : reply.junctions) {
        w.BeginObject()
            .Field("id", j.junction_id)
            .Field("type", std::string(core::JunctionTypeName(j.type)))
            .Field("x", j.x)
            .Field("y", j.y)
            .Field("observations", j.observations)
            .Field("place_id", j.place_id)
            .Field("origin", std::string(core::JunctionOriginName(j.origin)))
            .Field("matched_id", j.matched_id)
            .EndObject();
      }
      w.EndArray().Key("edges").BeginArray();
      for (const core::CorridorEdgeInfo& e : reply.edges) {
        w.BeginObject()
            .Field("id", e.edge_id)
            .Field("from", e.from_id)
            .Field("to", e.to_id)
            .Field("length_m", e.length_m)
            .Field("heading_change_deg", Degrees(e.heading_change_rad))
            .Field("traversals", e.traversals)
            .Field("width_m", e.width_m)
            .EndObject();
      }
      w.EndArray().Field("junction_count", reply.junction_count).Field("edge_count", reply.edge_count);
      if (listing.with_objects) WriteObjects(listing.objects, w);
      w.EndObject();
      out << w.str() << "\n";
      return;
    }
    if (reply.junctions.empty()) {
      out << "no junctions in map " << flags.GetString("map") << " yet\n";
      return;
    }
    TablePrinter junctions({{"JUNCTION", Align::kRight},
                            {"TYPE"},
                            {"POSITION"},
                            {"OBSERVATIONS", Align::kRight},
                            {"PLACE", Align::kRight},
                            {"ORIGIN"}});
    for (const core::JunctionInfo& j : reply.junctions) {
      std::string origin(core::JunctionOriginName(j.origin));
      if (j.matched_id != 0) origin += " (" + JunctionLabel(j.matched_id) + ")";
      junctions.AddRow({JunctionLabel(j.junction_id), std::string(core::JunctionTypeName(j.type)),
                        "(" + FormatFixed(j.x, 1) + ", " + FormatFixed(j.y, 1) + ")", std::to_string(j.observations),
                        j.place_id ? std::to_string(j.place_id) : "-", origin});
    }
    junctions.Print(out);
    if (reply.junction_count > reply.junctions.size()) {
      out << "and " << reply.junction_count - reply.junctions.size() << " more junctions\n";
    }
    if (reply.edges.empty()) return;
    out << "\n";
    TablePrinter edges({{"EDGE", Align::kRight},
                        {"FROM", Align::kRight},
                        {"TO", Align::kRight},
                        {"LENGTH (m)", Align::kRight},
                        {"TURN (deg)", Align::kRight},
                        {"TRAVERSALS", Align::kRight},
                        {"WIDTH (m)", Align::kRight}});
    for (const core::CorridorEdgeInfo& e : reply.edges) {
      edges.AddRow({EdgeLabel(e.edge_id), JunctionLabel(e.from_id), JunctionLabel(e.to_id), FormatFixed(e.length_m, 1),
                    FormatFixed(Degrees(e.heading_change_rad), 0), std::to_string(e.traversals),
                    e.width_m > 0 ? FormatFixed(e.width_m, 1) : "-"});
    }
    edges.Print(out);
    if (reply.edge_count > reply.edges.size()) {
      out << "and " << reply.edge_count - reply.edges.size() << " more edges\n";
    }
    if (listing.with_objects) PrintObjects(listing.objects, out);
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreateJunctionsCommand() { return std::make_unique<JunctionsCommand>(); }

}  // namespace placegraph::cli
