#include "client/sim/junction_scan_set.h"

#include <array>
#include <map>

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

JunctionScanSetOptions SmallSet() {
  JunctionScanSetOptions o;
  o.buildings = 2;
  o.scans_per_class = 12;
  o.building = testing::SmallBuildingOptions();
  return o;
}

TEST(GenerateJunctionScanSet, ClassesAreBalanced) {
  auto set = GenerateJunctionScanSet(SmallSet());
  ASSERT_TRUE(set.ok()) << set.status().ToString();
  std::array<int, 5> counts{};
  for (const LabelledScan& s : *set) ++counts[static_cast<size_t>(s.truth)];
  for (size_t c = 0; c < 5; ++c) EXPECT_EQ(counts[c], 12) << "class " << c;
}

TEST(GenerateJunctionScanSet, LabelsAreTheTruthAtTheScanPose) {
  const JunctionScanSetOptions options = SmallSet();
  auto set = GenerateJunctionScanSet(options);
  ASSERT_TRUE(set.ok());
  std::map<int, GeneratedBuilding> buildings;
  for (const LabelledScan& s : *set) {
    if (!buildings.count(s.building)) buildings.emplace(s.building, *JunctionScanBuilding(options, s.building));
    const GeneratedBuilding& b = buildings.at(s.building);
    const JunctionTruth truth(b.grid, b.labels, {kCorridorLabel}, options.truth);
    const Eigen::Vector2d p = s.scan.pose.translation.head<2>();
    EXPECT_EQ(s.truth, truth.At(b.labels.LabelAt(p), p));
  }
}

TEST(GenerateJunctionScanSet, EveryScannerModelTakesScans) {
  auto set = GenerateJunctionScanSet(SmallSet());
  ASSERT_TRUE(set.ok());
  std::map<std::string, size_t> beams;
  for (const LabelledScan& s : *set) beams[s.scanner] = s.scan.ranges_m.size();
  EXPECT_EQ(beams.at("sick-180"), 181u);
  EXPECT_EQ(beams.at("urg-270"), 726u);
  EXPECT_EQ(beams.at("lidar-360"), 720u);
}

TEST(GenerateJunctionScanSet, SameSeedSameScans) {
  auto a = GenerateJunctionScanSet(SmallSet());
  auto b = GenerateJunctionScanSet(SmallSet());
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->size(), b->size());
  for (size_t i = 0; i < a->size(); ++i) EXPECT_EQ((*a)[i].scan.ranges_m, (*b)[i].scan.ranges_m);
}

TEST(JunctionScanSetOptions, ValidateNamesTheBrokenRule) {
  JunctionScanSetOptions o;
  o.scanners.clear();
  EXPECT_NE(o.Validate().message().find("scanner"), std::string::npos);
  o = JunctionScanSetOptions{};
  o.min_door_width_m = 1.2;
  o.max_door_width_m = 1.0;
  EXPECT_NE(o.Validate().message().find("door_width"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
