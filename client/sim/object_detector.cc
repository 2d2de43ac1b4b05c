#include "client/sim/object_detector.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "client/sim/coco_classes.h"
#include "client/sim/robot_simulator.h"
#include "client/sim/visibility.h"

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kCameraHeightM = 1.0;      // above the floor
constexpr double kObjectCentreHeightM = 0.5;
constexpr double kObjectHalfWidthM = 0.25;  // every class the size of a chair, for the boxes
constexpr double kObjectHalfHeightM = 0.4;
constexpr double kVerticalFovRad = 60.0 * kDegree;

bool IsProbability(double p) { return p >= 0.0 && p <= 1.0; }

float Clamp01(double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); }

}  // namespace

Status DetectionOptions::Validate() const {
  if (!(aperture_deg > 0.0 && aperture_deg <= 360.0)) return InvalidArgument("aperture_deg must be in (0, 360]");
  if (!(max_range_m > 0.0)) return InvalidArgument("detection max_range_m must be > 0");
  for (const auto& [value, name] : {std::pair{miss_probability, "miss_probability"},
                                    std::pair{confusion_probability, "confusion_probability"}}) {
    if (!IsProbability(value)) return InvalidArgument(std::string(name) + " must be in [0, 1]");
  }
  if (!(false_positives_per_frame >= 0.0)) return InvalidArgument("false_positives_per_frame must be >= 0");
  if (!(bearing_noise_deg >= 0.0)) return InvalidArgument("bearing_noise_deg must be >= 0");
  if (!(min_confidence >= 0.0 && min_confidence < 1.0)) return InvalidArgument("min_confidence must be in [0, 1)");
  if (delay_keyframes < 0) return InvalidArgument("delay_keyframes must be >= 0");
  if (delay_jitter_keyframes < 0) return InvalidArgument("delay_jitter_keyframes must be >= 0");
  return Status::Ok();
}

ObjectDetector::ObjectDetector(const OccupancyGrid& grid, const std::vector<PlacedObject>& objects,
                               const DetectionOptions& options)
    : grid_(grid), objects_(objects), options_(options) {
  assert(options.Validate().ok());
}

bool ObjectDetector::InView(const Eigen::Vector2d& position, double yaw, const PlacedObject& object) const {
  const Eigen::Vector2d d = object.position - position;
  if (d.squaredNorm() > options_.max_range_m * options_.max_range_m) return false;
  if (options_.aperture_deg < 360.0) {
    const double bearing = AngleDifference(yaw, std::atan2(d.y(), d.x()));
    if (std::abs(bearing) > 0.5 * options_.aperture_deg * kDegree) return false;
  }
  const CellIndex from = grid_.WorldToCell(position);
  return grid_.IsFree(from) && LineOfSight(grid_, from, grid_.WorldToCell(object.position));
}

DetectorOutput ObjectDetector::Detect(const Eigen::Vector2d& position, double yaw, Rng& rng) const {
  const double aperture = options_.aperture_deg * kDegree;
  const double confidence_span = 1.0 - options_.min_confidence;
  DetectorOutput raw;
  const auto emit = [&](uint16_t class_id, double bearing, double distance, bool sure, uint32_t object_id) {
    core::Detection d;
    d.class_id = class_id;
    // A true, correctly classified object tends to score high; the rest tend to score low.
    const double u = sure ? std::max(rng.UniformDouble(), rng.UniformDouble())
                          : std::min(rng.UniformDouble(), rng.UniformDouble());
    d.confidence = static_cast<float>(options_.min_confidence + confidence_span * u);
    d.bearing_rad = static_cast<float>(bearing);
    // Image x grows to the right, bearings to the left; the aperture spans the image.
    d.bbox_cx = Clamp01(0.5 - bearing / aperture);
    d.bbox_cy = Clamp01(0.5 + std::atan2(kCameraHeightM - kObjectCentreHeightM, distance) / kVerticalFovRad);
    d.bbox_w = Clamp01(2.0 * std::atan2(kObjectHalfWidthM, distance) / aperture);
    d.bbox_h = Clamp01(2.0 * std::atan2(kObjectHalfHeightM, distance) / kVerticalFovRad);
    raw.detections.push_back(d);
    raw.object_ids.push_back(object_id);
  };
  for (size_t i = 0; i < objects_.size(); ++i) {
    const PlacedObject& object = objects_[i];
    if (!InView(position, yaw, object)) continue;
    if (rng.Bernoulli(options_.miss_probability)) continue;
    const Eigen::Vector2d d = object.position - position;
    double bearing = AngleDifference(0.0, AngleDifference(yaw, std::atan2(d.y(), d.x())) +
                                              options_.bearing_noise_deg * kDegree * rng.Normal());
    // A camera cannot report a bearing outside its own image.
    if (options_.aperture_deg < 360.0) bearing = std::clamp(bearing, -0.5 * aperture, 0.5 * aperture);
    uint16_t class_id = object.class_id;
    const bool confused = rng.Bernoulli(options_.confusion_probability);
    if (confused) {
      // Any other class, uniformly.
      class_id = static_cast<uint16_t>((class_id + rng.UniformInt(1, kNumCocoClasses - 1)) % kNumCocoClasses);
    }
    emit(class_id, bearing, d.norm(), !confused, static_cast<uint32_t>(i + 1));
  }
  const double mean = options_.false_positives_per_frame;
  const int spurious = static_cast<int>(mean) + (rng.Bernoulli(mean - std::floor(mean)) ? 1 : 0);
  for (int k = 0; k < spurious; ++k) {
    const auto class_id = static_cast<uint16_t>(rng.UniformInt(0, kNumCocoClasses - 1));
    const double bearing = std::min(rng.Uniform(-0.5, 0.5) * aperture, std::numbers::pi);
    emit(class_id, bearing, rng.Uniform(0.5, options_.max_range_m), false, 0);
  }
  // Report in a random order so nothing can be read from the position in the list.
  std::vector<size_t> order(raw.detections.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  rng.Shuffle(order);
  DetectorOutput out;
  for (const size_t i : order) {
    out.detections.push_back(raw.detections[i]);
    out.object_ids.push_back(raw.object_ids[i]);
  }
  return out;
}

}  // namespace placegraph::sim
