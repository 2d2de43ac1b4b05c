#include "service/mapping/localization/edge_type_factor.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::localization {
namespace {

using core::JunctionType;

TEST(EdgeTypeFactor, BothEndsAgreeingGiveOne) {
  EXPECT_EQ(EdgeTypeFactor(JunctionType::kT, JunctionType::kT, JunctionType::kEnd, JunctionType::kEnd), 1.0);
}

TEST(EdgeTypeFactor, OneEndWrongGivesPointThreeFive) {
  EXPECT_EQ(EdgeTypeFactor(JunctionType::kL, JunctionType::kT, JunctionType::kEnd, JunctionType::kEnd), 0.35);
  EXPECT_EQ(EdgeTypeFactor(JunctionType::kT, JunctionType::kT, JunctionType::kL, JunctionType::kEnd), 0.35);
}

TEST(EdgeTypeFactor, BothEndsWrongGiveOneEighth) {
  EXPECT_EQ(EdgeTypeFactor(JunctionType::kL, JunctionType::kT, JunctionType::kCross, JunctionType::kEnd), 0.125);
}

TEST(EdgeTypeFactor, EndNotReachedYetCannotDisagree) {
  EXPECT_EQ(EdgeTypeFactor(JunctionType::kT, JunctionType::kT, JunctionType::kNone, JunctionType::kEnd), 1.0);
  EXPECT_EQ(EdgeTypeFactor(JunctionType::kL, JunctionType::kT, JunctionType::kNone, JunctionType::kEnd), 0.35);
}

}  // namespace
}  // namespace placegraph::mapping::localization
