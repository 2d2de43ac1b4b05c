#include "client/cli/category_list_flags.h"

#include <gtest/gtest.h>

namespace placegraph::cli {
namespace {

TEST(ParseCategoryFlags, NoFlagsGiveTheDefaultListAndAUniformPrior) {
  Result<core::MapCategories> c = ParseCategoryFlags("", "");
  ASSERT_TRUE(c.ok());
  EXPECT_TRUE(c->names.empty());
  EXPECT_TRUE(c->prior.empty());
}

TEST(ParseCategoryFlags, CategoriesLeftOutOfThePriorShareWhatIsLeft) {
  Result<core::MapCategories> c = ParseCategoryFlags("office,corridor,lab", "office=0.5");
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_EQ(c->names, (std::vector<std::string>{"office", "corridor", "lab"}));
  EXPECT_EQ(c->prior, (std::vector<double>{0.5, 0.25, 0.25}));
}

TEST(ParseCategoryFlags, APriorOnTheDefaultListNamesItsCategories) {
  Result<core::MapCategories> c = ParseCategoryFlags("", "corridor=0.3");
  ASSERT_TRUE(c.ok()) << c.status().message();
  ASSERT_EQ(c->prior.size(), 8u);
  EXPECT_DOUBLE_EQ(c->prior[1], 0.3);
  EXPECT_DOUBLE_EQ(c->prior[0], 0.1);
}

TEST(ParseCategoryFlags, BadFlagsNameTheirRule) {
  EXPECT_NE(ParseCategoryFlags("office,lab", "kitchen=0.2").status().message().find("'kitchen'"), std::string::npos);
  EXPECT_NE(ParseCategoryFlags("office,lab", "office=-1").status().message().find("> 0"), std::string::npos);
  EXPECT_NE(ParseCategoryFlags("office,lab", "office").status().message().find("NAME=P"), std::string::npos);
  EXPECT_NE(ParseCategoryFlags("office,lab,hall", "office=0.6,lab=0.5").status().message().find("leaving nothing"),
            std::string::npos);
  EXPECT_NE(ParseCategoryFlags("office,,lab", "").status().message().find("1..64"), std::string::npos);
  EXPECT_NE(ParseCategoryFlags("office,office", "").status().message().find("twice"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::cli
