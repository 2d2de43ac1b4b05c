// --block-edge-after's form, and the report it makes from the keyframe it follows.
#include "client/sim/edge_block_report.h"

#include <gtest/gtest.h>

namespace placegraph::sim {
namespace {

TEST(EdgeBlockAfter, ReadsAKeyframeAndAnEdge) {
  auto block = ParseEdgeBlockAfter("12:281474976710657", "pallet");
  ASSERT_TRUE(block.ok()) << block.status().ToString();
  EXPECT_EQ(block->keyframe_id, 12u);
  EXPECT_EQ(block->edge_id, 281474976710657u);
  EXPECT_EQ(block->reason, "pallet");
}

TEST(EdgeBlockAfter, RefusesOtherForms) {
  for (const char* bad : {"", "12", "12:", ":5", "0:5", "12:0", "a:5", "12:5x", "-1:5", "1:2:3"}) {
    auto block = ParseEdgeBlockAfter(bad, "r");
    ASSERT_FALSE(block.ok()) << bad;
    EXPECT_NE(block.status().message().find("KEYFRAME:EDGE"), std::string::npos) << block.status().message();
  }
}

TEST(EdgeBlockAfter, TheReportIsTheRobotsOnItsMapAtTheKeyframesStamp) {
  core::Keyframe k;
  k.map_id = "lab";
  k.robot_id = "robot-1";
  k.keyframe_id = 12;
  k.stamp_ns = 5'000'000'000;
  const core::EdgeStateReport r = BlockReport(*ParseEdgeBlockAfter("12:40", "door shut"), k);
  EXPECT_EQ(r.map_id, "lab");
  EXPECT_EQ(r.robot_id, "robot-1");
  EXPECT_EQ(r.edge_id, 40u);
  EXPECT_TRUE(r.blocked);
  EXPECT_EQ(r.reason, "door shut");
  EXPECT_EQ(r.stamp_ns, 5'000'000'000);
}

}  // namespace
}  // namespace placegraph::sim
