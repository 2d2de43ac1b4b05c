// An object's ground-plane position from the bearings two (or more) camera poses saw it at
// (topological-localization-edge-weights Fig. 4, pin-hole model). The object tracker calls it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_BEARING_TRIANGULATION_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_BEARING_TRIANGULATION_H_

#include <optional>
#include <span>

#include <Eigen/Core>

namespace placegraph::mapping::edge_objects {

// A back-projected ray in the map frame: the camera's position and the direction it saw the object in.
struct CameraRay {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double direction_rad = 0;  // map-frame heading of the ray: the camera's yaw plus the bearing β
};

// β of Fig. 4 from the box centre's normalised image x (0 left edge, 1 right edge) with the
// pin-hole model of aperture α: tan β = (1 - 2 x) tan(α / 2), left positive.
double BearingFromImageX(double bbox_cx, double alpha_rad);

// The ray of a bearing β (left positive from the camera axis) seen from `position` heading `yaw`.
CameraRay RayOf(const Eigen::Vector2d& position, double yaw, double bearing_rad);

// Fig. 4: the intersection O of the rays from A and B. None when they meet at an angle below
// `min_angle_rad` (nearly parallel: no depth) or behind either camera.
std::optional<Eigen::Vector2d> TriangulateBearings(const CameraRay& a, const CameraRay& b, double min_angle_rad);

// The point nearest every ray of a track in the least-squares sense (Fig. 4 over all of a track's
// frames, which averages the bearing and pose noise of each). None when the rays span less than
// `min_angle_rad` or the point lies behind a camera.
std::optional<Eigen::Vector2d> IntersectRays(std::span<const CameraRay> rays, double min_angle_rad);

}  // namespace placegraph::mapping::edge_objects

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_BEARING_TRIANGULATION_H_
