#include "service/mapping/localization/node_type_factor.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::localization {
namespace {

using core::JunctionType;

TEST(NodeTypeFactor, SameTypeGivesOne) {
  EXPECT_EQ(NodeTypeFactor(JunctionType::kT, JunctionType::kT), 1.0);
  EXPECT_EQ(NodeTypeFactor(JunctionType::kEnd, JunctionType::kEnd), 1.0);
}

TEST(NodeTypeFactor, OtherTypeWithoutEndGivesHalf) {
  EXPECT_EQ(NodeTypeFactor(JunctionType::kT, JunctionType::kL), 0.5);
  EXPECT_EQ(NodeTypeFactor(JunctionType::kCross, JunctionType::kT), 0.5);
}

TEST(NodeTypeFactor, EndOnEitherSideOfAMismatchGivesZero) {
  EXPECT_EQ(NodeTypeFactor(JunctionType::kEnd, JunctionType::kL), 0.0);
  EXPECT_EQ(NodeTypeFactor(JunctionType::kCross, JunctionType::kEnd), 0.0);
}

TEST(NodeTypeFactor, MapJunctionWithoutTypeAgreesWithNothing) {
  EXPECT_EQ(NodeTypeFactor(JunctionType::kT, JunctionType::kNone), 0.5);
}

}  // namespace
}  // namespace placegraph::mapping::localization
