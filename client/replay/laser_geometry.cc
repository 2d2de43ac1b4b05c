#include "client/replay/laser_geometry.h"

#include <cmath>
#include <numbers>

namespace placegraph::replay {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kDefaultRangeMaxM = 80.0;

}  // namespace

LaserGeometry FlaserGeometry(size_t beams, const CarmenLog& log, double range_max_m) {
  LaserGeometry g;
  g.angle_min_rad = -90.0 * kDegree;
  double fov = log.NumericParam("laser_front_laser_fov", 0.0);
  std::string fov_source = "PARAM laser_front_laser_fov";
  if (fov > 2.0 * std::numbers::pi + 1e-3) fov *= kDegree;  // some logs state it in degrees
  if (!(fov > 0.0)) {
    fov = std::numbers::pi;
    fov_source = "180 degree field of view";
  }
  const double resolution = log.NumericParam("laser_front_laser_resolution", 0.0) * kDegree;
  const double n = static_cast<double>(beams);
  if (resolution > 0.0 && (n - 1.0) * resolution <= fov + 0.5 * resolution) {
    g.angle_increment_rad = resolution;
    g.source = "PARAM laser_front_laser_resolution";
  } else if (beams == 180 || beams == 181) {
    g.angle_increment_rad = 1.0 * kDegree;
    g.source = "CARMEN rule for " + std::to_string(beams) + " beams";
  } else if (beams == 360 || beams == 361) {
    g.angle_increment_rad = 0.5 * kDegree;
    g.source = "CARMEN rule for " + std::to_string(beams) + " beams";
  } else {
    g.angle_increment_rad = beams > 1 ? fov / (n - 1.0) : fov;
    g.source = fov_source + " over the beams";
  }
  if (range_max_m > 0.0) {
    g.range_max_m = range_max_m;
  } else {
    g.range_max_m = log.NumericParam("robot_front_laser_max", kDefaultRangeMaxM);
    if (!(g.range_max_m > 0.0)) g.range_max_m = kDefaultRangeMaxM;
  }
  return g;
}

LaserGeometry RobotLaserGeometry(const StatedGeometry& stated, double range_max_m) {
  LaserGeometry g;
  g.angle_min_rad = stated.start_angle_rad;
  g.angle_increment_rad = stated.resolution_rad;
  g.range_max_m = range_max_m > 0.0 ? range_max_m : stated.max_range_m;
  if (!(g.range_max_m > 0.0)) g.range_max_m = kDefaultRangeMaxM;
  g.source = "ROBOTLASER1 line";
  return g;
}

}  // namespace placegraph::replay
