// The simulated camera's object detector: objects in line of sight, in range and inside the
// aperture, with misses, false positives, class confusion and confidences. SimulateRun calls it.
#ifndef PLACEGRAPH_CLIENT_SIM_OBJECT_DETECTOR_H_
#define PLACEGRAPH_CLIENT_SIM_OBJECT_DETECTOR_H_

#include <cstdint>
#include <vector>

#include "client/sim/occupancy_grid.h"
#include "client/sim/rng.h"
#include "client/sim/room_semantics.h"
#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct DetectionOptions {
  bool enabled = true;                  // publish a DetectionSet per keyframe (possibly empty)
  double aperture_deg = 90.0;           // horizontal field of view centred on the heading; 360: all round
  double max_range_m = 6.0;             // objects further away are not detected
  double miss_probability = 0.1;        // chance a visible object is not reported
  double false_positives_per_frame = 0.05;  // mean number of spurious detections per keyframe
  double confusion_probability = 0.05;  // chance a detection carries a wrong class
  double bearing_noise_deg = 1.0;       // std dev of the reported bearing
  double min_confidence = 0.3;          // confidences are drawn in [min_confidence, 1)
  int delay_keyframes = 0;              // a DetectionSet is published this many keyframes late ...
  int delay_jitter_keyframes = 0;       // ... plus up to this many more (uniform)

  // Names the broken rule: aperture in (0, 360], range > 0, probabilities in [0, 1],
  // rates and noise >= 0, min_confidence in [0, 1), delays >= 0.
  Status Validate() const;
};

struct DetectorOutput {
  std::vector<core::Detection> detections;
  std::vector<uint32_t> object_ids;  // per detection: true object id (index + 1), 0 = false positive
};

class ObjectDetector {
 public:
  // Keeps references to `grid` and `objects`, which must outlive it. Options must be valid.
  ObjectDetector(const OccupancyGrid& grid, const std::vector<PlacedObject>& objects, const DetectionOptions& options);

  // Detections from a camera at `position` looking along `yaw` (true pose): an object is a
  // candidate when in range, inside the aperture and in line of sight (visibility.h rule).
  DetectorOutput Detect(const Eigen::Vector2d& position, double yaw, Rng& rng) const;

  // True when `object` could be seen at all from this pose (range, aperture, line of sight).
  bool InView(const Eigen::Vector2d& position, double yaw, const PlacedObject& object) const;

 private:
  const OccupancyGrid& grid_;
  const std::vector<PlacedObject>& objects_;
  DetectionOptions options_;
};

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_OBJECT_DETECTOR_H_
