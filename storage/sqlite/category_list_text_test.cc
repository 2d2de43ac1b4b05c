#include "storage/sqlite/category_list_text.h"

#include <gtest/gtest.h>

namespace placegraph::storage::sqlite {
namespace {

TEST(CategoryListText, NamesReadBackInTheirOrder) {
  const std::vector<std::string> names = {"office", "corridor", "meeting_room"};
  EXPECT_EQ(JoinCategoryNames(names), "office,corridor,meeting_room");
  EXPECT_EQ(SplitCategoryNames(JoinCategoryNames(names)), names);
  EXPECT_TRUE(SplitCategoryNames("").empty());
}

TEST(CategoryListText, PriorReadsBackExactly) {
  const std::vector<double> prior = {0.1, 1.0 / 3.0, 2.5};
  Result<std::vector<double>> back = SplitCategoryPrior(JoinCategoryPrior(prior));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, prior);
  EXPECT_EQ(JoinCategoryPrior({}), "");
  EXPECT_TRUE(SplitCategoryPrior("")->empty());
}

TEST(CategoryListText, PriorThatIsNoNumberIsAnError) {
  Result<std::vector<double>> bad = SplitCategoryPrior("0.5,half");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("'half'"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::storage::sqlite
