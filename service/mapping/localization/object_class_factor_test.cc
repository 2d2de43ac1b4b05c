#include "service/mapping/localization/object_class_factor.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::localization {
namespace {

TEST(ObjectClassFactor, EveryObjectMatchedGivesOne) { EXPECT_EQ(ObjectClassFactor(0, 0.8), 1.0); }

TEST(ObjectClassFactor, ThreeUnmatchedGiveTable2sPointEightCubed) {
  EXPECT_NEAR(ObjectClassFactor(3, 0.8), 0.512, 1e-12);
}

}  // namespace
}  // namespace placegraph::mapping::localization
