// The samples every phase of the ingest benchmark sends: N robots x M keyframes, each with
// 200 landmark ids and a detection set of 10 detections.
#ifndef PLACEGRAPH_BENCH_INGEST_SAMPLE_SET_H_
#define PLACEGRAPH_BENCH_INGEST_SAMPLE_SET_H_

#include <string>
#include <vector>

#include "service/core/ingest_messages.h"

namespace placegraph::bench {

struct SampleSetOptions {
  int robots = 3;                   // N
  int keyframes_per_robot = 2000;   // M
  int landmarks = 200;              // landmark ids per keyframe
  int detections = 10;              // detections per keyframe
  std::string map_id = "bench-floor";
};

struct RobotSamples {
  std::string robot_id;
  std::vector<core::Keyframe> keyframes;
  std::vector<core::DetectionSet> detections;  // one per keyframe, same order
};

std::vector<RobotSamples> MakeSampleSet(const SampleSetOptions& options);

// Serialized (XCDR1) sizes, near enough to give the raw floors samples of the same size.
int WireBytes(const core::Keyframe& keyframe);
int WireBytes(const core::DetectionSet& detections);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_INGEST_SAMPLE_SET_H_
