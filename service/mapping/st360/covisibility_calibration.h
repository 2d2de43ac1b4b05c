// How alike two views of one spot are for this fleet's landmark tracker: the co-visibility ratio
// of consecutive keyframes taken without moving (a robot turning on the spot), learned online.
// A tracker that misses landmarks lowers it; the segmenter divides R_Co by it before each test.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_COVISIBILITY_CALIBRATION_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_COVISIBILITY_CALIBRATION_H_

#include <cstdint>

#include "service/mapping/st360/st360_options.h"

namespace placegraph::mapping::st360 {

class CovisibilityCalibration {
 public:
  explicit CovisibilityCalibration(const CalibrationOptions& options) : options_(options) {}

  // The co-visibility ratio of two consecutive keyframes of one robot `moved_m` apart; only those
  // taken on the spot teach anything.
  void Observe(double r_co, double moved_m);

  // R_Co / (same-spot R_Co), at most 1: the ratio as a tracker that misses nothing would see it.
  double Normalize(double r_co) const;
  double same_spot_ratio() const { return same_spot_; }

 private:
  CalibrationOptions options_;
  double same_spot_ = 1.0;  // a tracker that misses nothing sees one spot alike every time
  uint64_t samples_ = 0;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_COVISIBILITY_CALIBRATION_H_
