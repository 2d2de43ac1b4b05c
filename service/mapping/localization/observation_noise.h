// What a robot's detectors do to an exact observation (ObservePath): lengths, turns and d_n off,
// objects missed and invented, junction types mistaken. Tests and bench/localize use it to make
// realistic queries; placegraph-eval has its own simulator.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBSERVATION_NOISE_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBSERVATION_NOISE_H_

#include <cstdint>
#include <random>

#include "service/core/queries.h"

namespace placegraph::mapping::localization {

struct ObservationNoise {
  double length_sigma_m = 0.8;      // travelled_m and each object's d_n, Gaussian
  double turn_sigma_rad = 0.05;     // turn_rad, Gaussian
  double type_error = 0.1;          // a detected junction of another type, this often
  double missed_objects = 0.3;      // an object not reported, this often
  double false_positives = 0.1;     // an object invented, per reported object (at least one chance a step)
  uint16_t classes = 3;             // invented objects are of class 1..classes
};

// Degrades `request` in place.
void AddObservationNoise(core::LocalizeRequest& request, const ObservationNoise& noise, std::mt19937_64& rng);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBSERVATION_NOISE_H_
