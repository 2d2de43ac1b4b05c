// `placegraph render --map M --png OUT [--floorplan PLAN.png|MAP.yaml] [--resolution M] [--scale N]`:
// the live map drawn into a PNG, over its floor plan when one is given, else on a plain canvas
// spanning the keyframes. The rooms of PLAN_gt_segmentation.png beside an image plan are used when
// present (free cells of no room drawn grey); a map_server YAML gives its own resolution and origin.
//
// The junction layer is drawn over the places: junctions by type (END square, T triangle, L diamond,
// CROSS star) and the corridor edges between them.
//
// --json prints {"map_id": "lab", "png": "out.png", "floorplan": "plan.png" (or ""),
// "places": 12, "keyframes": 900, "junctions": 8, "corridor_edges": 9}.

#include <algorithm>

#include "client/cli/command_interface.h"
#include "client/cli/image_commands.h"
#include "client/cli/json_writer.h"
#include "client/cli/map_png.h"
#include "client/map_layer_query.h"
#include "client/render/live_layer.h"

namespace placegraph::cli {
namespace {

class RenderCommand : public QueryCommand<render::MapLayers> {
 public:
  std::string name() const override { return RenderCommandText().name; }
  std::string synopsis() const override { return RenderCommandText().synopsis; }
  std::string summary() const override { return RenderCommandText().summary; }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "map id (required)");
    flags->DefineString("png", "", "OUT", "PNG file to write (required)");
    DefineMapPngFlags(flags);
  }
  Status CheckArguments(const options::Flags& flags) const override {
    if (flags.GetString("map").empty()) return InvalidArgument("render needs --map");
    if (flags.GetString("png").empty()) return InvalidArgument("render needs --png");
    return CheckMapPngFlags(flags, flags.GetString("png"), "--png");
  }
  Result<render::MapLayers> Query(Client& client, const options::Flags& flags) const override {
    render::MapLayers layers;
    Result<core::MapQueryReply> places = QueryMapLayer(client, flags.GetString("map"));
    if (!places.ok()) return places.status();
    layers.places = std::move(places).value();
    Result<core::JunctionsReply> junctions = client.GetJunctions(flags.GetString("map"));
    if (!junctions.ok()) return junctions.status();
    layers.junctions = std::move(junctions).value();
    return layers;
  }
  Status WriteFiles(const render::MapLayers& layers, const options::Flags& flags) const override {
    return WriteMapPng(layers, flags.GetString("map"), flags, flags.GetString("png"));
  }
  void Print(const render::MapLayers& layers, const options::Flags& flags, bool json, std::ostream& out) const override {
    const core::MapQueryReply& reply = layers.places;
    const size_t places = static_cast<size_t>(
        std::count_if(reply.places.begin(), reply.places.end(), [](const auto& p) { return p.merged_into_id == 0; }));
    const std::string plan = flags.GetString("floorplan");
    if (json) {
      JsonWriter w;
      w.BeginObject()
          .Field("map_id", flags.GetString("map"))
          .Field("png", flags.GetString("png"))
          .Field("floorplan", plan)
          .Field("places", static_cast<uint64_t>(places))
          .Field("keyframes", static_cast<uint64_t>(reply.keyframes.size()))
          .Field("junctions", static_cast<uint64_t>(layers.junctions.junctions.size()))
          .Field("corridor_edges", static_cast<uint64_t>(layers.junctions.edges.size()))
          .EndObject();
      out << w.str() << "\n";
      return;
    }
    out << "wrote " << flags.GetString("png") << ": map "
        << flags.GetString("map") << ", " << places << " places, " << reply.keyframes.size() << " keyframes, "
        << layers.junctions.junctions.size() << " junctions, " << (plan.empty() ? "on a plain canvas" : "over " + plan) << "\n";
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreateRenderCommand() { return std::make_unique<RenderCommand>(); }

}  // namespace placegraph::cli
