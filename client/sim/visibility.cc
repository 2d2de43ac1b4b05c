#include "client/sim/visibility.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace placegraph::sim {

Status VisibilityOptions::Validate() const {
  if (!(max_range_m > 0.0)) return InvalidArgument("max_range_m must be > 0");
  if (!(bucket_size_m > 0.0)) return InvalidArgument("bucket_size_m must be > 0");
  return Status::Ok();
}

VisibilityIndex::VisibilityIndex(const OccupancyGrid& grid, const std::vector<Landmark>& landmarks,
                                 const VisibilityOptions& options)
    : grid_(grid), landmarks_(landmarks), options_(options) {
  assert(options.Validate().ok());
  buckets_x_ = std::max(1, static_cast<int>(std::ceil(grid.width() * grid.resolution() / options.bucket_size_m)));
  buckets_y_ = std::max(1, static_cast<int>(std::ceil(grid.height() * grid.resolution() / options.bucket_size_m)));
  buckets_.resize(static_cast<size_t>(buckets_x_) * static_cast<size_t>(buckets_y_));
  for (size_t i = 0; i < landmarks.size(); ++i) {
    const Eigen::Vector2d q = (landmarks[i].position - grid.origin()) / options.bucket_size_m;
    const int bx = std::clamp(static_cast<int>(std::floor(q.x())), 0, buckets_x_ - 1);
    const int by = std::clamp(static_cast<int>(std::floor(q.y())), 0, buckets_y_ - 1);
    buckets_[static_cast<size_t>(by) * static_cast<size_t>(buckets_x_) + static_cast<size_t>(bx)].push_back(
        static_cast<uint32_t>(i));
  }
}

bool LineOfSight(const OccupancyGrid& grid, CellIndex from, CellIndex to) {
  int x = from.x;
  int y = from.y;
  const int dx = std::abs(to.x - x);
  const int dy = -std::abs(to.y - y);
  const int sx = x < to.x ? 1 : -1;
  const int sy = y < to.y ? 1 : -1;
  int err = dx + dy;
  while (true) {
    if (!grid.IsFree({x, y})) return false;
    if (x == to.x && y == to.y) return true;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y += sy;
    }
  }
}

std::vector<uint64_t> VisibilityIndex::Visible(const Eigen::Vector2d& position) const {
  std::vector<uint64_t> ids;
  const CellIndex robot = grid_.WorldToCell(position);
  if (!grid_.IsFree(robot)) return ids;  // inside a wall nothing is in sight
  const double range = options_.max_range_m;
  const Eigen::Vector2d lo = (position - grid_.origin()).array() - range;
  const Eigen::Vector2d hi = (position - grid_.origin()).array() + range;
  const int bx0 = std::clamp(static_cast<int>(std::floor(lo.x() / options_.bucket_size_m)), 0, buckets_x_ - 1);
  const int by0 = std::clamp(static_cast<int>(std::floor(lo.y() / options_.bucket_size_m)), 0, buckets_y_ - 1);
  const int bx1 = std::clamp(static_cast<int>(std::floor(hi.x() / options_.bucket_size_m)), 0, buckets_x_ - 1);
  const int by1 = std::clamp(static_cast<int>(std::floor(hi.y() / options_.bucket_size_m)), 0, buckets_y_ - 1);
  for (int by = by0; by <= by1; ++by) {
    for (int bx = bx0; bx <= bx1; ++bx) {
      for (const uint32_t i : buckets_[static_cast<size_t>(by) * static_cast<size_t>(buckets_x_) + static_cast<size_t>(bx)]) {
        const Landmark& l = landmarks_[i];
        if ((l.position - position).squaredNorm() > range * range) continue;
        if (LineOfSight(grid_, robot, l.anchor)) ids.push_back(l.id);
      }
    }
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace placegraph::sim
