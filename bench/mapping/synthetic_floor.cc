#include "bench/mapping/synthetic_floor.h"

#include <cmath>

namespace placegraph::bench {

core::Keyframe SyntheticFloor::At(uint64_t n) const {
  const SyntheticFloorOptions& o = options_;
  const int robot = static_cast<int>(n % static_cast<uint64_t>(o.robots));
  const uint64_t k = n / static_cast<uint64_t>(o.robots);  // this robot's keyframe index
  const double row_length = o.room_size_m * o.rooms_per_row;
  const uint64_t per_row = static_cast<uint64_t>(row_length / o.step_m);
  const uint64_t swept = (k / per_row) * static_cast<uint64_t>(o.robots) + static_cast<uint64_t>(robot);
  const uint64_t row = o.rows > 0 ? swept % static_cast<uint64_t>(o.rows) : swept;
  const double along = static_cast<double>(k % per_row) * o.step_m;
  // Boustrophedon: odd rows run back; the row's centre line runs through its rooms.
  const bool back = (row % 2) == 1;
  const double x = back ? row_length - along - 0.01 : along + 0.01;
  const double y = (static_cast<double>(row) + 0.5) * o.room_size_m;

  core::Keyframe kf;
  kf.map_id = o.map_id;
  kf.robot_id = "bench-robot-" + std::to_string(robot + 1);
  kf.keyframe_id = k + 1;
  kf.stamp_ns = static_cast<int64_t>(k) * 500'000'000;
  kf.pose = core::Pose::Planar(x, y, back ? M_PI : 0.0);
  const uint64_t room_x = static_cast<uint64_t>(x / o.room_size_m);
  const uint64_t room = row * static_cast<uint64_t>(o.rooms_per_row) + room_x;
  // Landmark ids: room * 4 walls * per_wall + wall * per_wall + i, so rooms share none.
  const double in_room = x - static_cast<double>(room_x) * o.room_size_m;
  const int half = o.landmarks_per_wall / 2;
  const int first = in_room < o.room_size_m / 2 ? 0 : half;  // the nearer half of each side wall
  for (int wall = 0; wall < 4; ++wall) {
    for (int i = 0; i < o.landmarks_per_wall; ++i) {
      if ((wall % 2 == 0) && (i < first || i >= first + half)) continue;
      kf.landmark_ids.push_back(room * 4 * o.landmarks_per_wall + wall * o.landmarks_per_wall + i);
    }
  }
  return kf;
}

}  // namespace placegraph::bench
