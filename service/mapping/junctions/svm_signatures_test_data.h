// Constructed training signatures for the SVM tests: one depth profile per junction type
// (corridor walls at 1 m, outlets open), with noise. Not generated buildings: the mapping layer
// sits below the simulator.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SVM_SIGNATURES_TEST_DATA_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SVM_SIGNATURES_TEST_DATA_H_

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "service/mapping/junctions/svm_junction_classifier.h"

namespace placegraph::mapping::junctions::testing {

// N_b depths (over 12 m) of a robot 1 m from the junction centre in a 2 m wide corridor: open
// left (+90°), ahead (0°) and right (-90°) as `type` has them, walls elsewhere.
inline std::vector<float> TypeSignature(core::JunctionType type, int bins, std::mt19937_64& rng) {
  const bool left = type == core::JunctionType::kT || type == core::JunctionType::kCross || type == core::JunctionType::kL;
  const bool right = type == core::JunctionType::kT || type == core::JunctionType::kCross;
  const bool ahead = type == core::JunctionType::kNone || type == core::JunctionType::kCross;
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<float> s(static_cast<size_t>(bins));
  for (int b = 0; b < bins; ++b) {
    const double deg = -90.0 + (b + 0.5) * 180.0 / bins;
    double depth = 1.0 / std::max(0.05, std::abs(std::sin(deg * std::numbers::pi / 180.0)));  // side walls
    if (std::abs(deg) < 25.0) depth = ahead ? 12.0 : 2.0;
    if (deg > 45.0 && left) depth = 12.0;
    if (deg < -45.0 && right) depth = 12.0;
    s[static_cast<size_t>(b)] = static_cast<float>(std::clamp(std::min(depth, 12.0) / 12.0 + noise(rng), 0.0, 1.0));
  }
  return s;
}

inline std::vector<LabelledSignature> TypeSignatures(int per_class, int bins, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<LabelledSignature> out;
  for (const auto type : {core::JunctionType::kNone, core::JunctionType::kEnd, core::JunctionType::kT,
                          core::JunctionType::kL, core::JunctionType::kCross}) {
    for (int i = 0; i < per_class; ++i) out.push_back({TypeSignature(type, bins, rng), type});
  }
  return out;
}

}  // namespace placegraph::mapping::junctions::testing

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SVM_SIGNATURES_TEST_DATA_H_
