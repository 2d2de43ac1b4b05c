// `placegraph export --map M --format geojson|dot|png|snapshot --out FILE`: the whole map, read from
// placegraphd as one snapshot (the snapshot service, a chunk at a time), written as
//   snapshot  the snapshot itself (service/snapshot/snapshot.proto), for `placegraph import`
//   geojson   a Nav2 route server graph file (client/export/geojson_writer.h)
//   dot       a Graphviz graph (client/export/dot_writer.h)
//   png       the map drawn over its floor plan (--floorplan, as `placegraph render`)
//
// --json prints {"map_id": "lab", "format": "geojson", "out": "lab.geojson", "bytes": 5120,
// "places": 12, "junctions": 8, "keyframes": 900, "place_edges": 14, "corridor_edges": 9}.

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "client/cli/command_interface.h"
#include "client/cli/image_commands.h"
#include "client/cli/json_writer.h"
#include "client/cli/map_png.h"
#include "client/export/dot_writer.h"
#include "client/export/geojson_writer.h"
#include "client/snapshot_transfer.h"
#include "service/snapshot/snapshot_codec.h"

namespace placegraph::cli {
namespace {

constexpr const char* kFormats[] = {"geojson", "dot", "png", "snapshot"};

struct ExportedMap {
  Status status;
  std::string bytes;  // the snapshot as the daemon encoded it
  snapshot::MapSnapshot map;
};

Status WriteFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) return Internal("cannot write '" + path + "'");
  return Status::Ok();
}

class ExportCommand : public QueryCommand<ExportedMap> {
 public:
  std::string name() const override { return ExportCommandText().name; }
  std::string synopsis() const override { return ExportCommandText().synopsis; }
  std::string summary() const override { return ExportCommandText().summary; }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "map id (required)");
    flags->DefineString("format", "", "FORMAT", "geojson, dot, png or snapshot (required)");
    flags->DefineString("out", "", "FILE", "file to write (required)");
    DefineMapPngFlags(flags);  // png only
  }
  Status CheckArguments(const options::Flags& flags) const override {
    if (flags.GetString("map").empty()) return InvalidArgument("export needs --map");
    const std::string format = flags.GetString("format");
    if (std::find(std::begin(kFormats), std::end(kFormats), format) == std::end(kFormats)) {
      return InvalidArgument("--format must be geojson, dot, png or snapshot, not '" + format + "'");
    }
    const std::string out = flags.GetString("out");
    if (out.empty()) return InvalidArgument("export needs --out");
    if (format == "png") return CheckMapPngFlags(flags, out, "--out");
    return Status::Ok();
  }
  Result<ExportedMap> Query(Client& client, const options::Flags& flags) const override {
    ExportedMap exported;
    Result<std::string> bytes = FetchMapSnapshot(client, flags.GetString("map"));
    if (!bytes.ok()) return bytes.status();
    exported.bytes = std::move(bytes).value();
    Result<snapshot::MapSnapshot> map = snapshot::DecodeSnapshot(exported.bytes);
    if (!map.ok()) return Status(map.status().code(), "the daemon's snapshot: " + map.status().message());
    exported.map = std::move(map).value();
    return exported;
  }
  Status WriteFiles(const ExportedMap& e, const options::Flags& flags) const override {
    const std::string format = flags.GetString("format");
    const std::string out = flags.GetString("out");
    if (format == "snapshot") return WriteFile(out, e.bytes);
    if (format == "png") {
      render::MapLayers layers;
      layers.places.places = e.map.places;
      layers.places.keyframes = e.map.keyframes;
      layers.junctions.junctions = e.map.junctions;
      layers.junctions.edges = e.map.corridor_edges;
      return WriteMapPng(layers, flags.GetString("map"), flags, out);
    }
    const exporting::ExportGraph graph = exporting::BuildExportGraph(e.map);
    if (format == "dot") return WriteFile(out, exporting::WriteDot(graph));
    Result<std::string> geojson = exporting::WriteNav2GeoJson(graph);
    if (!geojson.ok()) return geojson.status();
    return WriteFile(out, *geojson);
  }
  void Print(const ExportedMap& e, const options::Flags& flags, bool json, std::ostream& out) const override {
    std::error_code ec;
    const uint64_t bytes = std::filesystem::file_size(flags.GetString("out"), ec);
    const auto places = static_cast<uint64_t>(
        std::count_if(e.map.places.begin(), e.map.places.end(), [](const auto& p) { return p.merged_into_id == 0; }));
    if (json) {
      JsonWriter w;
      w.BeginObject()
          .Field("map_id", flags.GetString("map"))
          .Field("format", flags.GetString("format"))
          .Field("out", flags.GetString("out"))
          .Field("bytes", ec ? uint64_t{0} : bytes)
          .Field("places", places)
          .Field("junctions", static_cast<uint64_t>(e.map.junctions.size()))
          .Field("keyframes", static_cast<uint64_t>(e.map.keyframes.size()))
          .Field("place_edges", static_cast<uint64_t>(e.map.place_edges.size()))
          .Field("corridor_edges", static_cast<uint64_t>(e.map.corridor_edges.size()))
          .EndObject();
      out << w.str() << "\n";
      return;
    }
    out << "wrote " << flags.GetString("out") << " (" << flags.GetString("format") << ", " << bytes
        << " bytes): map " << flags.GetString("map") << ", " << places << " places, " << e.map.junctions.size()
        << " junctions, " << e.map.keyframes.size() << " keyframes\n";
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreateExportCommand() { return std::make_unique<ExportCommand>(); }

}  // namespace placegraph::cli
