#include "client/render/plain_canvas.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

namespace placegraph::render {

Status PlainCanvasOptions::Validate() const {
  if (!(resolution > 0.0)) return InvalidArgument("canvas resolution must be > 0 m, got " + std::to_string(resolution));
  if (!(margin_m >= 0.0)) return InvalidArgument("canvas margin must be >= 0 m, got " + std::to_string(margin_m));
  if (!(empty_size_m > 0.0)) return InvalidArgument("empty canvas size must be > 0 m, got " + std::to_string(empty_size_m));
  if (max_side_cells < 1) return InvalidArgument("canvas max side must be >= 1 cell");
  return Status::Ok();
}

Result<sim::World> MakePlainCanvas(const std::vector<RenderedKeyframe>& keyframes, const PlainCanvasOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  Eigen::AlignedBox2d box;
  for (const RenderedKeyframe& k : keyframes) box.extend(k.position);
  const Eigen::Vector2d half_empty = Eigen::Vector2d::Constant(options.empty_size_m / 2);
  if (keyframes.empty()) box = Eigen::AlignedBox2d(-half_empty, half_empty);
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(options.margin_m);
  const Eigen::Vector2d size = box.sizes() + 2 * margin;
  if (size.maxCoeff() / options.resolution > options.max_side_cells) {
    return InvalidArgument("the keyframes span " + std::to_string(size.x()) + " m x " + std::to_string(size.y()) +
                           " m, over " + std::to_string(options.max_side_cells) + " cells of " +
                           std::to_string(options.resolution) + " m on a side; use a coarser resolution");
  }
  // Less a rounding hair, so 9.0 m at 0.1 m is 90 cells, not 91.
  const auto cells = [&](double metres) {
    return std::max(1, static_cast<int>(std::ceil(metres / options.resolution - 1e-6)));
  };
  sim::GridGeometry geometry;
  geometry.resolution = options.resolution;
  geometry.width = cells(size.x());
  geometry.height = cells(size.y());
  geometry.origin = box.min() - margin;
  sim::World world;
  world.name = "canvas";
  world.grid = sim::OccupancyGrid(geometry, sim::CellState::kFree);
  return world;
}

}  // namespace placegraph::render
