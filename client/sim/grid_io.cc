#include "client/sim/grid_io.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "client/sim/map_yaml.h"

namespace placegraph::sim {
namespace {

constexpr uint8_t kPgmFree = 254;
constexpr uint8_t kPgmOccupied = 0;
constexpr uint8_t kPgmUnknown = 205;

Result<std::string> ReadText(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return NotFound("map file '" + path.string() + "' does not exist");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFound("cannot open map file '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// map_server's trinary interpretation of one pixel.
CellState ClassifyPixel(uint8_t value, const MapYaml& yaml) {
  const double p = yaml.negate ? value / 255.0 : (255.0 - value) / 255.0;
  if (p > yaml.occupied_thresh) return CellState::kOccupied;
  if (p < yaml.free_thresh) return CellState::kFree;
  return CellState::kUnknown;
}

}  // namespace

GridGeometry GeometryForImage(const GreyImage& image, double resolution,
                              const Eigen::Vector2d& origin) {
  GridGeometry g;
  g.width = image.width;
  g.height = image.height;
  g.resolution = resolution;
  g.origin = origin;
  return g;
}

Result<OccupancyGrid> LoadMapYaml(const std::filesystem::path& yaml_path) {
  Result<std::string> text = ReadText(yaml_path);
  if (!text.ok()) return text.status();
  Result<MapYaml> yaml = ParseMapYaml(*text, yaml_path.string());
  if (!yaml.ok()) return yaml.status();
  std::filesystem::path image_path(yaml->image);
  if (image_path.is_relative()) image_path = yaml_path.parent_path() / image_path;
  Result<GreyImage> image = ReadGreyImage(image_path);
  if (!image.ok()) {
    return Status(image.status().code(), yaml_path.string() + ": " + image.status().message());
  }
  OccupancyGrid grid(GeometryForImage(*image, yaml->resolution, yaml->origin.head<2>()),
                     CellState::kUnknown);
  for (int row = 0; row < image->height; ++row) {
    for (int col = 0; col < image->width; ++col) {
      grid.set(CellOfPixel(*image, col, row), ClassifyPixel(image->at(col, row), *yaml));
    }
  }
  return grid;
}

Status WriteMapYaml(const OccupancyGrid& grid, const std::filesystem::path& yaml_path) {
  std::filesystem::path pgm_path = yaml_path;
  pgm_path.replace_extension(".pgm");
  GreyImage image;
  image.width = grid.width();
  image.height = grid.height();
  image.pixels.resize(grid.geometry().num_cells());
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      const CellState s = grid.at(CellOfPixel(image, col, row));
      image.pixels[static_cast<size_t>(row) * static_cast<size_t>(image.width) + static_cast<size_t>(col)] =
          s == CellState::kFree ? kPgmFree : s == CellState::kOccupied ? kPgmOccupied : kPgmUnknown;
    }
  }
  if (Status s = WriteGreyImage(pgm_path, image); !s.ok()) return s;

  MapYaml yaml;
  yaml.image = pgm_path.filename().string();
  yaml.resolution = grid.resolution();
  yaml.origin = Eigen::Vector3d(grid.origin().x(), grid.origin().y(), 0.0);
  std::ofstream out(yaml_path, std::ios::trunc);
  if (!out) return Internal("cannot open '" + yaml_path.string() + "' for writing");
  out << FormatMapYaml(yaml);
  out.close();
  if (!out) return Internal("failed writing '" + yaml_path.string() + "'");
  return Status::Ok();
}

Result<OccupancyGrid> LoadFloorPlan(const std::filesystem::path& image_path, double resolution) {
  if (!(resolution > 0.0)) return InvalidArgument("floor plan resolution must be > 0");
  Result<GreyImage> image = ReadGreyImage(image_path);
  if (!image.ok()) return image.status();
  OccupancyGrid grid(GeometryForImage(*image, resolution), CellState::kOccupied);
  for (int row = 0; row < image->height; ++row) {
    for (int col = 0; col < image->width; ++col) {
      if (image->at(col, row) >= kFloorPlanFreeMin) grid.set(CellOfPixel(*image, col, row), CellState::kFree);
    }
  }
  return grid;
}

}  // namespace placegraph::sim
