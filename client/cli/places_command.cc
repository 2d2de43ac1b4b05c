// `placegraph places --map M [--all]`: the places of a map, live ones unless --all.
//
// --json prints {"map_id": "lab", "places": [<place>, ...]} with each place as place_format.h
// writes it ("merged_into" 0 for a live place).

#include "client/cli/cell_format.h"
#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "client/cli/place_format.h"
#include "client/cli/table_printer.h"
#include "client/map_layer_query.h"

namespace placegraph::cli {
namespace {

using Align = TablePrinter::Align;

class PlacesCommand : public MapQueryCommand {
 public:
  std::string name() const override { return "places"; }
  std::string synopsis() const override { return "places --map M [--all]"; }
  std::string summary() const override { return "a map's places: category, keyframes, top objects"; }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "map id (required)");
    flags->DefineBool("all", "also list places merged into others");
  }
  Status CheckArguments(const options::Flags& flags) const override {
    if (flags.GetString("map").empty()) return InvalidArgument("places needs --map");
    return Status::Ok();
  }
  Result<core::MapQueryReply> Query(Client& client, const options::Flags& flags) const override {
    return QueryAllPlaces(client, flags.GetString("map"));
  }
  void Print(const core::MapQueryReply& reply, const options::Flags& flags, bool json,
             std::ostream& out) const override {
    const bool all = flags.GetBool("all");
    if (json) {
      JsonWriter w;
      w.BeginObject().Field("map_id", flags.GetString("map")).Key("places").BeginArray();
      for (const auto& p : reply.places) {
        if (all || p.merged_into_id == 0) WritePlaceJson(p, w);
      }
      w.EndArray().EndObject();
      out << w.str() << "\n";
      return;
    }
    TablePrinter table({{"PLACE", Align::kRight},
                        {"CATEGORY"},
                        {"KEYFRAMES", Align::kRight},
                        {"CENTROID"},
                        {"ROBOTS", Align::kRight},
                        {"TOP OBJECTS"}});
    size_t shown = 0;
    for (const auto& p : reply.places) {
      if (!all && p.merged_into_id != 0) continue;
      ++shown;
      std::string id = std::to_string(p.place_id);
      if (p.merged_into_id) id += " -> " + std::to_string(p.merged_into_id);
      table.AddRow({id, p.category.empty() ? "-" : p.category, std::to_string(p.keyframes),
                    "(" + FormatFixed(p.centroid_x, 1) + ", " + FormatFixed(p.centroid_y, 1) + ")",
                    std::to_string(RobotCount(p)), TopObjects(p, 3)});
    }
    if (shown == 0) {
      out << "no places in map " << flags.GetString("map") << " yet\n";
      return;
    }
    table.Print(out);
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreatePlacesCommand() { return std::make_unique<PlacesCommand>(); }

}  // namespace placegraph::cli
