#include "client/sim/map_yaml.h"

#include <gtest/gtest.h>

namespace placegraph::sim {
namespace {

TEST(ParseMapYaml, ReadsMapServerFields) {
  const auto yaml = ParseMapYaml(
      "image: lab.pgm   # the picture\nresolution: 0.025\norigin: [-10.5, 2, 0.0]\n"
      "negate: 1\noccupied_thresh: 0.7\nfree_thresh: 0.2\n",
      "lab.yaml");
  ASSERT_TRUE(yaml.ok()) << yaml.status().ToString();
  EXPECT_EQ(yaml->image, "lab.pgm");
  EXPECT_DOUBLE_EQ(yaml->resolution, 0.025);
  EXPECT_DOUBLE_EQ(yaml->origin.x(), -10.5);
  EXPECT_DOUBLE_EQ(yaml->origin.y(), 2.0);
  EXPECT_TRUE(yaml->negate);
  EXPECT_DOUBLE_EQ(yaml->occupied_thresh, 0.7);
  EXPECT_DOUBLE_EQ(yaml->free_thresh, 0.2);
}

TEST(ParseMapYaml, MissingFieldNamesFileAndField) {
  const auto yaml = ParseMapYaml("image: a.pgm\norigin: [0, 0, 0]\n", "floor1.yaml");
  ASSERT_FALSE(yaml.ok());
  EXPECT_EQ(yaml.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(yaml.status().message().find("floor1.yaml"), std::string::npos);
  EXPECT_NE(yaml.status().message().find("resolution"), std::string::npos);
}

TEST(ParseMapYaml, NonNumericResolutionIsRejected) {
  const auto yaml = ParseMapYaml("image: a.pgm\nresolution: fine\norigin: [0, 0, 0]\n", "m.yaml");
  ASSERT_FALSE(yaml.ok());
  EXPECT_NE(yaml.status().message().find("'resolution'"), std::string::npos);
}

TEST(ParseMapYaml, OriginNeedsThreeNumbers) {
  EXPECT_FALSE(ParseMapYaml("image: a.pgm\nresolution: 0.1\norigin: [0, 0]\n", "m.yaml").ok());
  EXPECT_FALSE(ParseMapYaml("image: a.pgm\nresolution: 0.1\norigin: 0\n", "m.yaml").ok());
}

TEST(ParseMapYaml, InvertedThresholdsAreRejected) {
  const auto yaml = ParseMapYaml(
      "image: a.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.1\nfree_thresh: 0.5\n", "m.yaml");
  ASSERT_FALSE(yaml.ok());
  EXPECT_NE(yaml.status().message().find("free_thresh < occupied_thresh"), std::string::npos);
}

TEST(FormatMapYaml, ReadsBackExactly) {
  MapYaml in;
  in.image = "b.pgm";
  in.resolution = 0.1 / 3.0;
  in.origin = Eigen::Vector3d(-1.0 / 7.0, 12.3456789, 0.0);
  const auto out = ParseMapYaml(FormatMapYaml(in), "b.yaml");
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(out->resolution, in.resolution);
  EXPECT_EQ(out->origin, in.origin);
  EXPECT_EQ(out->image, in.image);
}

}  // namespace
}  // namespace placegraph::sim
