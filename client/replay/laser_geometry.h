// Where each beam of a CARMEN scan points and how far the scanner reaches: FLASER lines carry
// only their beam count, so it comes from the count and the log's PARAM lines. The replay uses it.
#ifndef PLACEGRAPH_CLIENT_REPLAY_LASER_GEOMETRY_H_
#define PLACEGRAPH_CLIENT_REPLAY_LASER_GEOMETRY_H_

#include <cstddef>
#include <string>

#include "client/replay/carmen_log.h"

namespace placegraph::replay {

struct LaserGeometry {
  double angle_min_rad = 0.0;        // first beam, from the heading (left positive)
  double angle_increment_rad = 0.0;  // between beams
  double range_max_m = 0.0;          // readings at or beyond it are "no return"
  std::string source;                // how it was found, for the replay's report
};

// FLASER geometry for `beams` beams. The first beam points at -90° (CARMEN's front laser). The
// increment is the PARAM laser_front_laser_resolution (degrees) when the beams then fit the field
// of view, else CARMEN's rule by count: 1° for 180 and 181 beams (intel, aces), 0.5° for 360 and 361
// (freiburg-079, csail), else the field of view (PARAM laser_front_laser_fov, radians or degrees,
// default 180°) over beams - 1. range_max_m: `range_max_m` when > 0, else PARAM
// robot_front_laser_max, else 80 m (SICK LMS scanners log a missing return as 81.83 or 81.91 m).
LaserGeometry FlaserGeometry(size_t beams, const CarmenLog& log, double range_max_m);

// A ROBOTLASER1 line states its own geometry; `range_max_m` > 0 overrides its maximum range.
LaserGeometry RobotLaserGeometry(const StatedGeometry& stated, double range_max_m);

}  // namespace placegraph::replay

#endif  // PLACEGRAPH_CLIENT_REPLAY_LASER_GEOMETRY_H_
