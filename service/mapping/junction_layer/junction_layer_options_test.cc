#include "service/mapping/junction_layer/junction_layer_options.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::junction_layer {
namespace {

TEST(JunctionLayerOptions, DefaultsAreThePapersAndValid) {
  const JunctionLayerOptions o;
  EXPECT_TRUE(o.Validate().ok());
  EXPECT_EQ(o.clustering.d_max_m, 4.0);
  EXPECT_EQ(o.clustering.n_min, 2);
  EXPECT_EQ(o.patrol.max_missed_passes, 3);
}

TEST(JunctionLayerOptions, ValidatePrefixesThePart) {
  JunctionLayerOptions o;
  o.edges.max_length_m = 0;
  EXPECT_EQ(o.Validate().message(), "edges.max_length_m must be > 0");
  o = {};
  o.clustering.n_min = 0;
  EXPECT_EQ(o.Validate().message(), "clustering.n_min must be >= 1");
}

TEST(JunctionLayerOptionTable, EveryMemberHasAKeyAndAComment) {
  const auto& table = JunctionLayerOptionTable();
  EXPECT_EQ(table.size(), 12u);
  for (const auto& option : table) EXPECT_FALSE(option.comment.empty()) << option.key;
  EXPECT_NE(options::FindOption(table, "clustering.d_max_m"), nullptr);
  EXPECT_NE(options::FindOption(table, "patrol.max_missed_passes"), nullptr);
  EXPECT_NE(options::FindOption(table, "placement.lookahead_m"), nullptr);
}

}  // namespace
}  // namespace placegraph::mapping::junction_layer
