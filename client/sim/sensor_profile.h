// Named sets of SLAM and sensor errors for placegraph-sim and placegraph-eval: `ideal` (a perfect
// front end, the options' defaults), `realistic` (a visual-SLAM robot as published), `harsh` (twice that).
#ifndef PLACEGRAPH_CLIENT_SIM_SENSOR_PROFILE_H_
#define PLACEGRAPH_CLIENT_SIM_SENSOR_PROFILE_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "client/sim/simulation_options.h"

namespace placegraph::sim {

enum class SensorProfile { kIdeal, kRealistic, kHarsh };

// "ideal", "realistic", "harsh", in that order (the --profile choices).
std::vector<std::string> SensorProfileNames();
std::string_view SensorProfileName(SensorProfile profile);
// nullopt for a name that is none of SensorProfileNames().
std::optional<SensorProfile> ParseSensorProfile(std::string_view name);

// Sets the SLAM, detector-latency and laser error fields of `options` to the profile's figures
// (README "Sensor profiles" gives each with its source); every other field is left as it is.
// kIdeal restores those fields to the defaults of a default-constructed SimulationOptions.
void ApplySensorProfile(SensorProfile profile, SimulationOptions& options);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_SENSOR_PROFILE_H_
