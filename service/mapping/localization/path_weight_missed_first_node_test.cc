#include "service/mapping/localization/path_weight_missed_first_node.h"

#include <gtest/gtest.h>

#include <vector>

#include "service/mapping/localization/path_weight_detected_first_node.h"

namespace placegraph::mapping::localization {
namespace {

TEST(PathWeightMissedFirstNode, PerfectPathGivesOne) {
  EXPECT_EQ(PathWeightMissedFirstNode(1.0, 1.0, std::vector<double>{2, 2}), 1.0);
}

TEST(PathWeightMissedFirstNode, FirstFactorOfTwoReducesToEq3) {
  // §3.3: with α_0 = α_1 the first factor is 2 and Eq. 1 is Eq. 3.
  const std::vector<double> edges = {1.2, 1.7, 0.9};
  EXPECT_DOUBLE_EQ(PathWeightMissedFirstNode(1.0, 1.0, edges), PathWeightDetectedFirstNode(edges));
}

TEST(PathWeightMissedFirstNode, WrongEndTypeLeavesOnlyTheObjects) {
  // f_0 = 0 (an End node mistaken): the first edge counts through its objects alone.
  EXPECT_DOUBLE_EQ(PathWeightMissedFirstNode(0.0, 0.64, std::vector<double>{}), 0.64 / 2);
}

}  // namespace
}  // namespace placegraph::mapping::localization
