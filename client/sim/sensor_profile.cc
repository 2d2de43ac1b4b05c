#include "client/sim/sensor_profile.h"

#include <algorithm>

namespace placegraph::sim {
namespace {

// The fields a profile owns; `ideal` is their defaults, `harsh` doubles each error of `realistic`.
struct ProfileFigures {
  double drift_xy_m_per_sqrt_m;
  double drift_yaw_deg_per_sqrt_m;
  double noise_xy_m;
  double noise_yaw_deg;
  double landmark_dropout;
  double lost_probability;
  int detection_delay_jitter_keyframes;
  double range_noise_m;
  double bad_beam_probability;
};

ProfileFigures IdealFigures() {
  const SimulationOptions d;
  return {d.slam.drift_xy_m_per_sqrt_m, d.slam.drift_yaw_deg_per_sqrt_m, d.slam.noise_xy_m, d.slam.noise_yaw_deg,
          d.slam.landmark_dropout, d.slam.lost_probability, d.detections.delay_jitter_keyframes,
          d.scans.range_noise_m, d.scans.bad_beam_probability};
}

// README "Sensor profiles" gives the source of each figure.
constexpr ProfileFigures kRealistic{
    .drift_xy_m_per_sqrt_m = 0.02,    // 0.10 m after 25 m without a loop closure: 0.4 % of distance
    .drift_yaw_deg_per_sqrt_m = 0.3,  // 1.5° after 25 m
    .noise_xy_m = 0.03,               // per-keyframe jitter of a visual-SLAM pose estimate
    .noise_yaw_deg = 1.0,
    .landmark_dropout = 0.33,         // two views of a scene re-observe about two thirds of its features
    .lost_probability = 0.005,        // one tracking loss in 200 keyframes
    .detection_delay_jitter_keyframes = 3,  // a detector behind the keyframe rate by up to 3 keyframes
    .range_noise_m = 0.03,            // a 2D lidar's stated accuracy, ±30 mm
    .bad_beam_probability = 0.05,     // dark, glossy or glass surfaces return no usable echo
};

ProfileFigures Harsh() {
  ProfileFigures h = kRealistic;
  h.drift_xy_m_per_sqrt_m *= 2;
  h.drift_yaw_deg_per_sqrt_m *= 2;
  h.noise_xy_m *= 2;
  h.noise_yaw_deg *= 2;
  h.landmark_dropout = std::min(1.0, 2 * h.landmark_dropout);
  h.lost_probability = std::min(1.0, 2 * h.lost_probability);
  h.detection_delay_jitter_keyframes *= 2;
  h.range_noise_m *= 2;
  h.bad_beam_probability = std::min(1.0, 2 * h.bad_beam_probability);
  return h;
}

}  // namespace

std::vector<std::string> SensorProfileNames() { return {"ideal", "realistic", "harsh"}; }

std::string_view SensorProfileName(SensorProfile profile) {
  switch (profile) {
    case SensorProfile::kIdeal: return "ideal";
    case SensorProfile::kRealistic: return "realistic";
    case SensorProfile::kHarsh: return "harsh";
  }
  return "ideal";
}

std::optional<SensorProfile> ParseSensorProfile(std::string_view name) {
  for (SensorProfile p : {SensorProfile::kIdeal, SensorProfile::kRealistic, SensorProfile::kHarsh}) {
    if (SensorProfileName(p) == name) return p;
  }
  return std::nullopt;
}

void ApplySensorProfile(SensorProfile profile, SimulationOptions& options) {
  const ProfileFigures f = profile == SensorProfile::kIdeal       ? IdealFigures()
                           : profile == SensorProfile::kRealistic ? kRealistic
                                                                  : Harsh();
  options.slam.drift_xy_m_per_sqrt_m = f.drift_xy_m_per_sqrt_m;
  options.slam.drift_yaw_deg_per_sqrt_m = f.drift_yaw_deg_per_sqrt_m;
  options.slam.noise_xy_m = f.noise_xy_m;
  options.slam.noise_yaw_deg = f.noise_yaw_deg;
  options.slam.landmark_dropout = f.landmark_dropout;
  options.slam.lost_probability = f.lost_probability;
  options.detections.delay_jitter_keyframes = f.detection_delay_jitter_keyframes;
  options.scans.range_noise_m = f.range_noise_m;
  options.scans.bad_beam_probability = f.bad_beam_probability;
}

}  // namespace placegraph::sim
