#include "client/cli/map_png.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <optional>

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

}  // namespace

void DefineMapPngFlags(options::Flags* flags) {
  flags->DefineString("floorplan", "", "PLAN.png",
                      "floor plan to draw over: an image (rooms from PLAN_gt_segmentation.png beside it, "
                      "if any) or a map_server MAP.yaml (its resolution and origin)");
  flags->DefineString("resolution", "0.05", "M", "metres per floor-plan pixel (without a plan: per canvas cell)");
  flags->DefineInt("scale", 2, 1, 8, "N", "image pixels per plan pixel or canvas cell");
}

Status CheckMapPngFlags(const options::Flags& flags, const std::string& png_text, const std::string& png_flag) {
  const fs::path png = png_text;
  if (!HasPngExtension(png)) return InvalidArgument(png_flag + " must name a .png file, not '" + png.string() + "'");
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

Status WriteMapPng(const render::MapLayers& layers, const std::string& map_id, const options::Flags& flags,
                   const std::string& png) {
  const core::MapQueryReply& reply = layers.places;
  const render::LiveLayer layer = render::MakeLiveLayer(reply.keyframes, reply.places);
  Result<sim::World> world = Backdrop(flags, layer);
  if (!world.ok()) return world.status();
  render::RenderOptions options;
  options.pixels_per_cell = static_cast<int>(flags.GetInt("scale"));
  options.title = "map " + map_id + ": " + std::to_string(layer.live_places) + " places, " +
                  std::to_string(layer.keyframes.size()) + " keyframes, " +
                  std::to_string(layers.junctions.junctions.size()) + " junctions";
  options.junctions = layers.junctions.junctions;
  options.corridors = layers.junctions.edges;
  return render::RenderPlaces(*world, layer.keyframes, layer.edges, {}, png, options);
}

}  // namespace placegraph::cli
