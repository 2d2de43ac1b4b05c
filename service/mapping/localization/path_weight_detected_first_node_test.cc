#include "service/mapping/localization/path_weight_detected_first_node.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "service/mapping/localization/edge_weight.h"

namespace placegraph::mapping::localization {
namespace {

TEST(PathWeightDetectedFirstNode, Table2sEdge4To5Is072) {
  const double objects = 0.512 * std::exp(-0.005 * (12.70 + 2.51 + 0.56 + 0.26 + 1.69));
  const std::vector<double> edges = {EdgeWeight(1.0, 0.21, objects, 0.1)};
  EXPECT_NEAR(PathWeightDetectedFirstNode(edges), 0.72, 0.005);
}

TEST(PathWeightDetectedFirstNode, PerfectEdgesGiveOne) {
  EXPECT_EQ(PathWeightDetectedFirstNode(std::vector<double>{2, 2, 2}), 1.0);
}

TEST(PathWeightDetectedFirstNode, EachEdgeIsHalvedOnce) {
  EXPECT_DOUBLE_EQ(PathWeightDetectedFirstNode(std::vector<double>{1.0, 1.5}), 1.0 * 1.5 / 4);
}

}  // namespace
}  // namespace placegraph::mapping::localization
