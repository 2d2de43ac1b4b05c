// The ROS map_server map description (the small YAML file beside a map image): parsing
// and formatting. grid_io.h reads and writes maps through it.
#ifndef PLACEGRAPH_CLIENT_SIM_MAP_YAML_H_
#define PLACEGRAPH_CLIENT_SIM_MAP_YAML_H_

#include <string>
#include <string_view>

#include <Eigen/Core>

#include "service/core/status.h"

namespace placegraph::sim {

struct MapYaml {
  std::string image;                                 // image path, relative to the YAML file
  double resolution = 0.05;                          // metres per pixel
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // x, y, yaw of the lower-left pixel
  bool negate = false;                               // true: white is occupied
  double occupied_thresh = 0.65;                     // occupancy probability above: occupied
  double free_thresh = 0.196;                        // occupancy probability below: free
  std::string mode = "trinary";                      // trinary or scale (both read as trinary)

  // Names the broken rule: resolution > 0, 0 <= free_thresh < occupied_thresh <= 1,
  // image not empty, yaw 0 (rotated maps are not supported), mode trinary or scale.
  Status Validate() const;
};

// Parses the flat "key: value" subset map_server writes. `source` names the file in
// error messages. image, resolution and origin are required; the rest default as above.
Result<MapYaml> ParseMapYaml(std::string_view text, const std::string& source);

// The text of a map YAML file, with numbers that read back exactly.
std::string FormatMapYaml(const MapYaml& yaml);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_MAP_YAML_H_
