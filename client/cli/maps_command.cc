// `placegraph maps`: every map placegraphd keeps, with how much each holds.
//
// --json prints one object:
//   {"maps": [{"map_id": "lab", "created_ns": 1714564800000000000, "keyframes": 1200,
//              "robots": 2, "places": 14, "junctions": 6, "edges": 21}]}
// created_ns is the service's wall clock (Unix epoch, nanoseconds) when the map was created.

#include "client/cli/cell_format.h"
#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "client/cli/table_printer.h"

namespace placegraph::cli {
namespace {

using Align = TablePrinter::Align;

class MapsCommand : public MapQueryCommand {
 public:
  std::string name() const override { return "maps"; }
  std::string synopsis() const override { return "maps"; }
  std::string summary() const override {
    return "every map with its keyframes, robots, places, junctions, edges";
  }

  Result<core::MapQueryReply> Query(Client& client, const options::Flags& flags) const override {
    return client.ListMaps();
  }

  void Print(const core::MapQueryReply& reply, const options::Flags& flags, bool json,
             std::ostream& out) const override {
    if (json) {
      JsonWriter writer;
      writer.BeginObject().Key("maps").BeginArray();
      for (const core::MapInfo& map : reply.maps) {
        writer.BeginObject()
            .Field("map_id", map.map_id)
            .Field("created_ns", map.created_ns)
            .Field("keyframes", map.keyframes)
            .Field("robots", map.robots)
            .Field("places", map.places)
            .Field("junctions", map.junctions)
            .Field("edges", map.edges)
            .EndObject();
      }
      writer.EndArray().EndObject();
      out << writer.str() << "\n";
      return;
    }
    if (reply.maps.empty()) {
      out << "maps: none (create one with 'placegraph map create NAME')\n";
      return;
    }
    TablePrinter table({{"MAP"},
                        {"CREATED (UTC)"},
                        {"KEYFRAMES", Align::kRight},
                        {"ROBOTS", Align::kRight},
                        {"PLACES", Align::kRight},
                        {"JUNCTIONS", Align::kRight},
                        {"EDGES", Align::kRight}});
    for (const core::MapInfo& map : reply.maps) {
      table.AddRow({map.map_id, FormatUtc(map.created_ns), std::to_string(map.keyframes),
                    std::to_string(map.robots), std::to_string(map.places),
                    std::to_string(map.junctions), std::to_string(map.edges)});
    }
    table.Print(out);
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreateMapsCommand() { return std::make_unique<MapsCommand>(); }

}  // namespace placegraph::cli
