#include "service/mapping/st360/place_affinity.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

TEST(PlaceAffinity, AveragesTheObservedPairsBothWays) {
  PlaceAffinity a;
  a.Observe(1, 2, 0.8);
  a.Observe(2, 1, 0.4);
  EXPECT_DOUBLE_EQ(a.Between(1, 2).mean(), 0.6);
  EXPECT_EQ(a.Between(2, 1).pairs, 2u);
  EXPECT_EQ(a.Partners(1), (std::vector<uint64_t>{2}));
}

TEST(PlaceAffinity, UnobservedPairsAreEmpty) {
  PlaceAffinity a;
  EXPECT_EQ(a.Between(1, 2).pairs, 0u);
  EXPECT_DOUBLE_EQ(a.Between(1, 2).mean(), 0.0);
}

TEST(PlaceAffinity, MergeFoldsPairsIntoTheTarget) {
  PlaceAffinity a;
  a.Observe(1, 3, 0.2);
  a.Observe(2, 3, 0.6);
  a.Observe(1, 2, 0.9);
  a.Merge(2, 1);
  EXPECT_EQ(a.Between(1, 3).pairs, 2u);
  EXPECT_DOUBLE_EQ(a.Between(3, 1).mean(), 0.4);
  EXPECT_EQ(a.Between(1, 2).pairs, 0u) << "pairs inside one place are no affinity";
  EXPECT_EQ(a.Partners(3), (std::vector<uint64_t>{1}));
}

}  // namespace
}  // namespace placegraph::mapping::st360
