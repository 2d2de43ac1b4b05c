#include "service/mapping/place_category_filter.h"

#include <cmath>

#include <gtest/gtest.h>

namespace placegraph::mapping {
namespace {

std::vector<double> Peaked(size_t categories, size_t peak, double mass) {
  std::vector<double> v(categories, (1.0 - mass) / static_cast<double>(categories - 1));
  v[peak] = mass;
  return v;
}

TEST(PlaceCategoryFilter, StartsAtTheUniformPrior) {
  PlaceCategoryFilter filter(4, CategoryFilterOptions{});
  for (const double p : filter.posterior()) EXPECT_DOUBLE_EQ(p, 0.25);
  EXPECT_EQ(filter.updates(), 0u);
}

TEST(PlaceCategoryFilter, ConsistentFramesOutvoteAStrayOne) {
  PlaceCategoryFilter filter(8, CategoryFilterOptions{});
  for (int i = 0; i < 4; ++i) filter.Update(Peaked(8, 2, 0.5));
  filter.Update(Peaked(8, 5, 0.6));  // one frame the classifier got wrong
  EXPECT_EQ(filter.MapCategory(), 2u) << "maximum likelihood on the last frame would say 5";
}

TEST(PlaceCategoryFilter, ARealChangeWinsAfterEnoughFrames) {
  PlaceCategoryFilter filter(8, CategoryFilterOptions{});
  for (int i = 0; i < 3; ++i) filter.Update(Peaked(8, 2, 0.5));
  for (int i = 0; i < 4; ++i) filter.Update(Peaked(8, 6, 0.5));
  EXPECT_EQ(filter.MapCategory(), 6u);
}

TEST(PlaceCategoryFilter, CategoryPriorTipsAnAmbiguousFrame) {
  CategoryFilterOptions options;
  options.category_prior = {1.0, 4.0, 1.0};
  PlaceCategoryFilter filter(3, options);
  filter.Update({0.4, 0.35, 0.25});
  EXPECT_EQ(filter.MapCategory(), 1u);
}

TEST(CheckCategoryVector, RejectsWhatARobotMustNotSend) {
  EXPECT_TRUE(CheckCategoryVector({0.5, 0.5}, 2).ok());
  EXPECT_NE(CheckCategoryVector({0.5, 0.5}, 3).message().find("3 categories"), std::string::npos);
  EXPECT_NE(CheckCategoryVector({1.5, -0.5}, 2).message().find("negative"), std::string::npos);
  EXPECT_NE(CheckCategoryVector({0.5, 0.2}, 2).message().find("sums to"), std::string::npos);
  EXPECT_NE(CheckCategoryVector({std::nan(""), 1.0}, 2).message().find("finite"), std::string::npos);
}

TEST(CategoryFilterOptions, NamesTheBrokenRule) {
  CategoryFilterOptions options;
  options.stay_probability = 1.0;
  EXPECT_NE(options.Validate(8).message().find("stay_probability"), std::string::npos);
  options.stay_probability = 0.9;
  options.category_prior = {1.0, 1.0};
  EXPECT_NE(options.Validate(8).message().find("category_prior"), std::string::npos);
}

TEST(CheckMapCategories, AcceptsTheDefaultAndAListWithItsPrior) {
  EXPECT_TRUE(CheckMapCategories({}).ok());
  EXPECT_TRUE(CheckMapCategories({{"office", "corridor"}, {0.3, 0.7}}).ok());
  EXPECT_EQ(CategoryNamesOf({}), DefaultPlaceCategories());
  EXPECT_EQ(CategoryNamesOf({{"office", "corridor"}, {}}), (std::vector<std::string>{"office", "corridor"}));
}

TEST(CheckMapCategories, RefusesTwiceListedCommaAndPriorOfAnotherLength) {
  EXPECT_NE(CheckMapCategories({{"office", "office"}, {}}).message().find("listed twice"), std::string::npos);
  EXPECT_NE(CheckMapCategories({{"a,b"}, {}}).message().find("comma"), std::string::npos);
  EXPECT_NE(CheckMapCategories({{"office", "lab"}, {1.0}}).message().find("not one per category"), std::string::npos);
  EXPECT_FALSE(CheckMapCategories({{}, {1.0}}).ok()) << "the default list has 8 categories";
  EXPECT_FALSE(CheckMapCategories({{"office", ""}, {}}).ok());
}

}  // namespace
}  // namespace placegraph::mapping
