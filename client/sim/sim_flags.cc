#include "client/sim/sim_flags.h"

#include "client/sim/sensor_profile.h"

#include <charconv>
#include <cstdio>
#include <string>

namespace placegraph::sim {
namespace {

std::string Text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", v);
  return buffer;
}

// Every real-valued flag: its name, help and the field it sets.
template <typename Visit>
void ForEachRealFlag(SimulationOptions& o, Visit visit) {
  visit("drift-xy", "SLAM position drift, m per sqrt(m) driven", o.slam.drift_xy_m_per_sqrt_m);
  visit("drift-yaw-deg", "SLAM heading drift, degrees per sqrt(m) driven", o.slam.drift_yaw_deg_per_sqrt_m);
  visit("pose-noise-xy", "white position noise per keyframe, m", o.slam.noise_xy_m);
  visit("pose-noise-yaw-deg", "white heading noise per keyframe, degrees", o.slam.noise_yaw_deg);
  visit("landmark-dropout", "chance a visible landmark is missing from a keyframe", o.slam.landmark_dropout);
  visit("descriptor-bit-flip", "chance each descriptor bit flips (with --descriptors)", o.slam.descriptor_bit_flip);
  visit("lost-probability", "chance per keyframe that tracking is lost", o.slam.lost_probability);
  visit("landmark-range", "landmarks further than this are not seen, m", o.fleet.visibility.max_range_m);
  visit("objects-per-m2", "mean object density of a room", o.semantics.objects_per_m2);
  visit("aperture-deg", "camera aperture for detections, degrees (360: all round)", o.detections.aperture_deg);
  visit("detection-range", "objects further than this are not detected, m", o.detections.max_range_m);
  visit("miss-probability", "chance a visible object is not detected", o.detections.miss_probability);
  visit("false-positives", "mean spurious detections per keyframe", o.detections.false_positives_per_frame);
  visit("confusion", "chance a detection carries a wrong class", o.detections.confusion_probability);
  visit("scan-min-deg", "first laser beam from the heading, degrees", o.scans.angle_min_deg);
  visit("scan-max-deg", "last laser beam, degrees", o.scans.angle_max_deg);
  visit("scan-step-deg", "laser beam spacing, degrees", o.scans.angle_increment_deg);
  visit("scan-range", "laser maximum range, m", o.scans.range_max_m);
  visit("scan-noise", "laser range noise (std dev), m", o.scans.range_noise_m);
  visit("bad-beam-probability", "chance a beam's quality falls below 10", o.scans.bad_beam_probability);
  visit("loop-recall", "chance a re-entry is reported as a loop closure", o.loop_closures.recall);
  visit("robot-radius", "robot radius for collision-free tours, m", o.fleet.tour.planner.robot_radius_m);
}

// Parses a real-valued flag; INVALID_ARGUMENT naming it when the text is no number.
Status ParseReal(const options::Flags& flags, const char* name, double& value) {
  const std::string& text = flags.GetString(name);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    return InvalidArgument(std::string("--") + name + " wants a number, got '" + text + "'");
  }
  return Status::Ok();
}

}  // namespace

void DefineSimulationFlags(options::Flags& flags) {
  flags.DefineString("world", "", "FILE",
                     "building: a ROS map YAML or a floor-plan PNG (0.05 m/px); default: generated from --seed");
  flags.DefineInt("robots", 3, 1, 64, "N", "robots in the fleet");
  flags.DefineInt("seed", 1, 0, INT64_MAX, "S", "seed of the building, starts, tours and every sensor");
  flags.DefineString("map", "sim", "M", "map id the messages go to");
  flags.DefineChoice("profile", "ideal", SensorProfileNames(),
                     "SLAM and sensor errors (README \"Sensor profiles\"); the model flags below override it");
  flags.DefineInt("revisits", TourOptions{}.revisits_per_robot, 0, 1000, "N", "rooms each robot revisits");
  flags.DefineBool("descriptors", "attach landmark descriptors to keyframes");
  flags.DefineInt("detection-delay", 0, 0, 1000, "K", "detections are published K keyframes late");
  flags.DefineInt("detection-delay-jitter", 0, 0, 1000, "K", "... plus up to K more");
  flags.DefineBool("no-detections", "publish no detections");
  flags.DefineBool("no-scans", "publish no laser scans");
  flags.DefineBool("no-loop-closures", "publish no loop closures");
  flags.DefineString("landmarks-per-m", Text(LandmarkOptions{}.per_metre_of_wall), "X", "landmarks per metre of wall");
  SimulationOptions defaults;
  ForEachRealFlag(defaults, [&](const char* name, const char* help, double& value) {
    flags.DefineString(name, Text(value), "X", help);
  });
}

Result<SimulationOptions> SimulationOptionsFromFlags(const options::Flags& flags) {
  SimulationOptions o;
  o.seed = static_cast<uint64_t>(flags.GetInt("seed"));
  o.fleet.tour.num_robots = static_cast<int>(flags.GetInt("robots"));
  o.fleet.tour.revisits_per_robot = static_cast<int>(flags.GetInt("revisits"));
  o.fleet.robot.map_id = flags.GetString("map");
  o.fleet.robot.attach_descriptors = flags.GetBool("descriptors");
  o.detections.delay_keyframes = static_cast<int>(flags.GetInt("detection-delay"));
  // The profile first; then only the flags given on the command line, so each overrides it.
  ApplySensorProfile(*ParseSensorProfile(flags.GetString("profile")), o);
  if (flags.WasSet("detection-delay-jitter")) {
    o.detections.delay_jitter_keyframes = static_cast<int>(flags.GetInt("detection-delay-jitter"));
  }
  o.detections.enabled = !flags.GetBool("no-detections");
  o.scans.enabled = !flags.GetBool("no-scans");
  o.loop_closures.enabled = !flags.GetBool("no-loop-closures");
  Status bad;
  ForEachRealFlag(o, [&](const char* name, const char*, double& value) {
    if (bad.ok() && flags.WasSet(name)) bad = ParseReal(flags, name, value);
  });
  if (!bad.ok()) return bad;
  if (Status s = o.Validate(); !s.ok()) return s;
  return o;
}

Result<World> WorldFromFlags(const options::Flags& flags) {
  LandmarkOptions landmarks;
  landmarks.seed = static_cast<uint64_t>(flags.GetInt("seed"));
  if (Status s = ParseReal(flags, "landmarks-per-m", landmarks.per_metre_of_wall); !s.ok()) return s;
  if (Status s = landmarks.Validate(); !s.ok()) return s;
  const std::filesystem::path path = flags.GetString("world");
  if (path.empty()) {
    BuildingOptions building;
    building.seed = static_cast<uint64_t>(flags.GetInt("seed"));
    return MakeGeneratedWorld(building, landmarks);
  }
  if (path.extension() == ".yaml" || path.extension() == ".yml") return LoadYamlWorld(path, landmarks);
  const auto gt = GroundTruthPathFor(path);
  return LoadFloorPlanWorld(path, landmarks, std::filesystem::exists(gt) ? std::optional(gt) : std::nullopt);
}

}  // namespace placegraph::sim
