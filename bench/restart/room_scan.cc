#include "bench/restart/room_scan.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace placegraph::bench {
namespace {

// Distance along (dx, dy) from `from` to the lines `low` and `low + size` it heads for.
double ToWall(double from, double d, double low, double size) {
  if (d > 0) return (low + size - from) / d;
  if (d < 0) return (low - from) / d;
  return std::numeric_limits<double>::infinity();
}

}  // namespace

core::Scan RoomScanAt(const core::Keyframe& keyframe, const RoomScanOptions& options) {
  const double s = options.room_size_m;
  const double x = keyframe.pose.translation.x(), y = keyframe.pose.translation.y();
  const double room_x = std::floor(x / s) * s, room_y = std::floor(y / s) * s;
  core::Scan scan;
  scan.map_id = keyframe.map_id;
  scan.robot_id = keyframe.robot_id;
  scan.scan_id = keyframe.keyframe_id;
  scan.keyframe_id = keyframe.keyframe_id;
  scan.stamp_ns = keyframe.stamp_ns;
  scan.pose = keyframe.pose;
  scan.angle_min_rad = static_cast<float>(-M_PI);
  scan.angle_increment_rad = static_cast<float>(2 * M_PI / options.beams);
  scan.range_max_m = options.range_max_m;
  const double yaw = keyframe.pose.yaw();
  for (int i = 0; i < options.beams; ++i) {
    const double a = yaw + scan.angle_min_rad + i * static_cast<double>(scan.angle_increment_rad);
    const double dx = std::cos(a), dy = std::sin(a);
    const double across = ToWall(x, dx, room_x, s), along = ToWall(y, dy, room_y, s);
    double range = std::min(across, along);
    // Through the doorway the beam crosses the next room too (same rows, one room over).
    if (across < along && std::abs(y + across * dy - (room_y + s / 2)) < options.door_width_m / 2) {
      range = std::min(across + s / std::abs(dx), along);
    }
    scan.ranges_m.push_back(static_cast<float>(std::min(range, static_cast<double>(options.range_max_m))));
    scan.qualities.push_back(1.f);
  }
  return scan;
}

}  // namespace placegraph::bench
