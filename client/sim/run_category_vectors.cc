#include "client/sim/run_category_vectors.h"

#include <algorithm>

namespace placegraph::sim {

Result<RunCategoryVectors> DrawRunCategoryVectors(const SimulationRun& run, const std::vector<std::string>& names,
                                                  const CategoryVectorOptions& options, uint64_t seed) {
  if (Status s = options.Validate(names.size()); !s.ok()) return s;
  RunCategoryVectors out;
  for (size_t r = 0; r < run.robots.size(); ++r) {
    const RobotRun& robot = run.robots[r];
    Rng rng = Rng(seed).Fork(0xca7e).Fork(r);  // one stream per robot: robots do not share a classifier
    std::map<uint64_t, int64_t> stamps;
    for (const SimulationEvent& e : robot.events) {
      if (const core::Keyframe* k = e.keyframe()) stamps[k->keyframe_id] = k->stamp_ns;
    }
    for (const KeyframeTruth& truth : robot.keyframes) {
      if (truth.room_label == 0 || truth.room_label > run.truth.rooms.size()) continue;
      const std::string_view category = RoomCategoryName(run.truth.rooms[truth.room_label - 1].category);
      const auto it = std::find(names.begin(), names.end(), category);
      if (it == names.end()) continue;
      const size_t index = static_cast<size_t>(it - names.begin());
      const std::vector<double> drawn = DrawCategoryVector(index, names.size(), options, rng);
      const core::KeyframeRef keyframe{robot.robot_id, truth.keyframe_id};
      out.vectors[keyframe] = core::CategoryVector{run.map_id, robot.robot_id, truth.keyframe_id,
                                                   stamps[truth.keyframe_id],
                                                   std::vector<float>(drawn.begin(), drawn.end())};
      out.truth[keyframe] = index;
    }
  }
  return out;
}

}  // namespace placegraph::sim
