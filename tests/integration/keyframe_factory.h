// Builds valid robot samples for integration tests and benchmarks: a robot driving a straight
// line, 200 landmark ids a keyframe by default.
#ifndef PLACEGRAPH_TESTS_INTEGRATION_KEYFRAME_FACTORY_H_
#define PLACEGRAPH_TESTS_INTEGRATION_KEYFRAME_FACTORY_H_

#include <string>

#include "service/core/ingest_messages.h"

namespace placegraph::testing {

inline core::Keyframe MakeKeyframe(const std::string& map_id, const std::string& robot_id,
                                   uint64_t keyframe_id, size_t landmarks = 200) {
  core::Keyframe k;
  k.map_id = map_id;
  k.robot_id = robot_id;
  k.keyframe_id = keyframe_id;
  k.stamp_ns = static_cast<int64_t>(keyframe_id) * 500'000'000;
  k.pose = core::Pose::Planar(0.5 * static_cast<double>(keyframe_id), 1.0, 0.1);
  for (size_t i = 0; i < landmarks; ++i) k.landmark_ids.push_back(keyframe_id * 10 + i);
  return k;
}

}  // namespace placegraph::testing

#endif  // PLACEGRAPH_TESTS_INTEGRATION_KEYFRAME_FACTORY_H_
