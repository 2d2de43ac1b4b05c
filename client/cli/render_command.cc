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
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "client/map_layer_query.h"
#include "client/render/live_layer.h"
#include "client/render/place_render.h"
#include "client/render/plain_canvas.h"
#include "client/sim/world.h"

namespace placegraph::cli {
namespace {

namespace fs = std::filesystem;

// Metres per plan pixel (or canvas cell); nullopt unless a number > 0.
std::optional<double> Resolution(const options::Flags& flags) {
  const std::string& text = flags.GetString("resolution");
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(value > 0.0)) return std::nullopt;
  return value;
}

std::string LowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool HasPngExtension(const fs::path& path) { return LowerExtension(path) == ".png"; }

// A map_server map (what placegraph-sim --world-out and most robots' mappers write) carries its
// own resolution and origin; an image is a benchmark plan at --resolution with its origin at 0.
bool IsMapYaml(const fs::path& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".yaml" || ext == ".yml";
}

// The plan's world with its ground-truth rooms when they lie beside it; no landmarks (not drawn).
Result<sim::World> LoadPlan(const fs::path& plan, double resolution) {
  sim::LandmarkOptions no_landmarks;
  no_landmarks.per_metre_of_wall = 0.0;
  std::optional<fs::path> rooms;
  std::error_code ec;
  if (const fs::path gt = sim::GroundTruthPathFor(plan); !IsMapYaml(plan) && fs::is_regular_file(gt, ec)) rooms = gt;
  Result<sim::World> world = IsMapYaml(plan) ? sim::LoadYamlWorld(plan, no_landmarks)
                                             : sim::LoadFloorPlanWorld(plan, no_landmarks, rooms, resolution);
  if (!world.ok()) return Status(world.status().code(), "floor plan '" + plan.string() + "': " + world.status().message());
  return world;
}

// What the map is drawn on: the floor plan when given, else a plain canvas around the keyframes.
Result<sim::World> Backdrop(const options::Flags& flags, const render::LiveLayer& layer) {
  const double resolution = Resolution(flags).value_or(0.05);
  if (const std::string plan = flags.GetString("floorplan"); !plan.empty()) return LoadPlan(plan, resolution);
  render::PlainCanvasOptions canvas;
  canvas.resolution = resolution;
  return render::MakePlainCanvas(layer.keyframes, canvas);
}

class RenderCommand : public QueryCommand<render::MapLayers> {
 public:
  std::string name() const override { return "render"; }
  std::string synopsis() const override {
    return "render --map M --png OUT [--floorplan PLAN.png]";
  }
  std::string summary() const override { return "draw the live map into a PNG, over its floor plan if given"; }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "map id (required)");
    flags->DefineString("png", "", "OUT", "PNG file to write (required)");
    flags->DefineString("floorplan", "", "PLAN.png",
                        "floor plan to draw over: an image (rooms from PLAN_gt_segmentation.png beside it, "
                        "if any) or a map_server MAP.yaml (its resolution and origin)");
    flags->DefineString("resolution", "0.05", "M", "metres per floor-plan pixel (without a plan: per canvas cell)");
    flags->DefineInt("scale", 2, 1, 8, "N", "image pixels per plan pixel or canvas cell");
  }
  Status CheckArguments(const options::Flags& flags) const override {
    if (flags.GetString("map").empty()) return InvalidArgument("render needs --map");
    const fs::path png = flags.GetString("png");
    if (png.empty()) return InvalidArgument("render needs --png");
    if (!HasPngExtension(png)) return InvalidArgument("--png must name a .png file, not '" + png.string() + "'");
    std::error_code ec;
    const fs::path folder = png.parent_path().empty() ? fs::path(".") : png.parent_path();
    if (!fs::is_directory(folder, ec)) {
      return InvalidArgument("cannot write '" + png.string() + "': no folder '" + folder.string() + "'");
    }
    const fs::path plan = flags.GetString("floorplan");
    if (!plan.empty() && !fs::is_regular_file(plan, ec)) {
      return InvalidArgument("--floorplan '" + plan.string() + "': no such file");
    }
    if (!Resolution(flags)) {
      return InvalidArgument("--resolution must be a number of metres > 0, got '" + flags.GetString("resolution") + "'");
    }
    return Status::Ok();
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
    const core::MapQueryReply& reply = layers.places;
    const render::LiveLayer layer = render::MakeLiveLayer(reply.keyframes, reply.places);
    Result<sim::World> world = Backdrop(flags, layer);
    if (!world.ok()) return world.status();
    render::RenderOptions options;
    options.pixels_per_cell = static_cast<int>(flags.GetInt("scale"));
    options.title = "map " + flags.GetString("map") + ": " + std::to_string(layer.live_places) + " places, " +
                    std::to_string(layer.keyframes.size()) + " keyframes, " +
                    std::to_string(layers.junctions.junctions.size()) + " junctions";
    options.junctions = layers.junctions.junctions;
    options.corridors = layers.junctions.edges;
    return render::RenderPlaces(*world, layer.keyframes, layer.edges, {}, flags.GetString("png"), options);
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
