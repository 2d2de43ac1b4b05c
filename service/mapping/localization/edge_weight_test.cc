#include "service/mapping/localization/edge_weight.h"

#include <gtest/gtest.h>

#include <cmath>

namespace placegraph::mapping::localization {
namespace {

TEST(ObjectProduct, Table2sPairsAndUnmatchedObjects) {
  ObjectCorrespondence c;
  c.d_o = {12.70, 2.51, 0.56, 0.26, 1.69};
  c.sum_d_o = 17.72;
  c.unmatched = 3;
  EXPECT_NEAR(ObjectProduct(c, 0.005, 0.8), 0.512 * std::exp(-0.005 * 17.72), 1e-12);
}

TEST(EdgeWeight, Table2sEdge4To5) {
  // f_j = 1, d_α = 0.21, the object product of Table 2: 0.979 + 0.469.
  const double objects = 0.512 * std::exp(-0.005 * 17.72);
  EXPECT_NEAR(EdgeWeight(1.0, 0.21, objects, 0.1), 1.4478, 1e-4);
}

TEST(EdgeWeight, PerfectEdgeGivesTwo) { EXPECT_EQ(EdgeWeight(1.0, 0.0, 1.0, 0.1), 2.0); }

TEST(EdgeWeight, NodeDistanceDifferenceShrinksTheNodeTerm) {
  EXPECT_NEAR(EdgeWeight(0.35, 10.0, 0.0, 0.1), 0.35 * std::exp(-1.0), 1e-12);
}

}  // namespace
}  // namespace placegraph::mapping::localization
