// `placegraph place ID --map M`: one place whole: object histogram, neighbours, robots.
//
// --json prints {"map_id": "lab", "place": <place>} as place_format.h writes it.

#include <cstdlib>

#include "client/cli/cell_format.h"
#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "client/cli/place_format.h"
#include "client/cli/table_printer.h"

namespace placegraph::cli {
namespace {

using Align = TablePrinter::Align;

uint64_t PlaceId(const options::Flags& flags) { return std::strtoull(flags.positional()[0].c_str(), nullptr, 10); }

class PlaceCommand : public MapQueryCommand {
 public:
  std::string name() const override { return "place"; }
  std::string synopsis() const override { return "place ID --map M"; }
  std::string summary() const override { return "one place: object histogram, neighbours, robots"; }
  std::vector<std::string> positional_names() const override { return {"ID"}; }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "map id (required)");
  }
  Status CheckArguments(const options::Flags& flags) const override {
    if (flags.GetString("map").empty()) return InvalidArgument("place needs --map");
    const std::string& id = flags.positional()[0];
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
      return InvalidArgument("place ID must be a number, not '" + id + "'");
    }
    return Status::Ok();
  }
  Result<core::MapQueryReply> Query(Client& client, const options::Flags& flags) const override {
    return client.GetPlace(flags.GetString("map"), PlaceId(flags));
  }
  void Print(const core::MapQueryReply& reply, const options::Flags& flags, bool json,
             std::ostream& out) const override {
    if (reply.places.empty()) return;
    const core::PlaceInfo& p = reply.places.front();
    if (json) {
      JsonWriter w;
      w.BeginObject().Field("map_id", flags.GetString("map")).Key("place");
      WritePlaceJson(p, w);
      w.EndObject();
      out << w.str() << "\n";
      return;
    }
    out << "place " << p.place_id << " in map " << flags.GetString("map");
    if (p.merged_into_id) out << " (merged into place " << p.merged_into_id << ")";
    out << "\n  category   " << CategoryText(p) << "\n  keyframes  "
        << p.keyframes << "\n  centroid   (" << FormatFixed(p.centroid_x, 2) << ", "
        << FormatFixed(p.centroid_y, 2) << ")\n  extent     (" << FormatFixed(p.min_x, 2) << ", "
        << FormatFixed(p.min_y, 2) << ") .. (" << FormatFixed(p.max_x, 2) << ", "
        << FormatFixed(p.max_y, 2) << ")\n  neighbours ";
    std::vector<std::string> neighbours;
    for (uint64_t n : p.neighbours) neighbours.push_back(std::to_string(n));
    out << ListWithRest(neighbours, static_cast<uint32_t>(NeighbourCount(p))) << "\n  robots     "
        << ListWithRest(p.robots, static_cast<uint32_t>(RobotCount(p))) << "\n\n";
    if (p.objects.empty()) {
      out << "no objects seen\n";
      return;
    }
    // SEEN: how many of the place's keyframes saw the class; once may be a false detection.
    TablePrinter table({{"OBJECT"}, {"CLASS", Align::kRight}, {"COUNT", Align::kRight}, {"SEEN", Align::kRight}});
    for (const core::ObjectCount& object : p.objects) {
      table.AddRow({ObjectClassName(object.class_id), std::to_string(object.class_id), std::to_string(object.count),
                    object.sightings == 0 ? "-" : std::to_string(object.sightings)});
    }
    table.Print(out);
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreatePlaceCommand() { return std::make_unique<PlaceCommand>(); }

}  // namespace placegraph::cli
