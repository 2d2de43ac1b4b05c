#include "service/mapping/localization/observation_noise.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::localization {
namespace {

core::LocalizeRequest ManyObjects() {
  core::LocalizeRequest r;
  r.first_node_detected = true;
  r.first_junction = core::JunctionType::kT;
  for (int k = 0; k < 200; ++k) {
    core::ObservedStep s{core::JunctionType::kL, 0.f, 10.f, {}};
    for (int i = 0; i < 10; ++i) s.objects.push_back({1, 0.f, static_cast<float>(i), 0});
    r.steps.push_back(s);
  }
  r.steps.back().junction = core::JunctionType::kNone;
  return r;
}

TEST(AddObservationNoise, MissesAboutTheShareOfObjectsAsked) {
  core::LocalizeRequest r = ManyObjects();
  ObservationNoise noise;
  noise.false_positives = 0;
  std::mt19937_64 rng(1);
  AddObservationNoise(r, noise, rng);
  size_t kept = 0;
  for (const auto& s : r.steps) kept += s.objects.size();
  EXPECT_NEAR(kept / 2000.0, 0.7, 0.04);
}

TEST(AddObservationNoise, MistakenTypesAreOtherTypesAndTheRobotStaysInsideItsEdge) {
  core::LocalizeRequest r = ManyObjects();
  ObservationNoise noise;
  noise.type_error = 1;
  std::mt19937_64 rng(2);
  AddObservationNoise(r, noise, rng);
  for (size_t k = 0; k + 1 < r.steps.size(); ++k) {
    EXPECT_NE(r.steps[k].junction, core::JunctionType::kL);
    EXPECT_NE(r.steps[k].junction, core::JunctionType::kNone);
  }
  EXPECT_EQ(r.steps.back().junction, core::JunctionType::kNone);
  EXPECT_NE(r.first_junction, core::JunctionType::kT);
}

TEST(AddObservationNoise, NoNoiseChangesNothing) {
  core::LocalizeRequest r = ManyObjects();
  ObservationNoise none{0, 0, 0, 0, 0, 3};
  std::mt19937_64 rng(3);
  AddObservationNoise(r, none, rng);
  EXPECT_EQ(r.steps[5].objects.size(), 10u);
  EXPECT_EQ(r.steps[5].travelled_m, 10.f);
}

}  // namespace
}  // namespace placegraph::mapping::localization
