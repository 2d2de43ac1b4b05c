#include "service/mapping/st360/covisibility_calibration.h"

#include <algorithm>

#include "service/mapping/st360/covisibility.h"

namespace placegraph::mapping::st360 {

void CovisibilityCalibration::Observe(double r_co, double moved_m) {
  if (!options_.enabled || moved_m > options_.same_spot_m) return;
  // A plain mean over the first samples, then a running one: quick to learn, slow to forget.
  ++samples_;
  const double rate = std::max(options_.rate, 1.0 / static_cast<double>(samples_));
  same_spot_ += rate * (r_co - same_spot_);
  same_spot_ = std::clamp(same_spot_, options_.min_same_spot_ratio, 1.0);
}

double CovisibilityCalibration::Normalize(double r_co) const { return CalibratedCovisibility(r_co, same_spot_); }

}  // namespace placegraph::mapping::st360
