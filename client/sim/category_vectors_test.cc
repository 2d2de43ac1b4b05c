#include "client/sim/category_vectors.h"

#include <algorithm>
#include <numeric>

#include <gtest/gtest.h>

namespace placegraph::sim {
namespace {

TEST(DrawCategoryVector, IsRightAboutTheAskedShareOfFrames) {
  Rng rng(5);
  CategoryVectorOptions options;
  options.accuracy = 0.6;
  int right = 0;
  constexpr int kFrames = 4000;
  for (int i = 0; i < kFrames; ++i) {
    const auto v = DrawCategoryVector(3, 8, options, rng);
    EXPECT_NEAR(std::accumulate(v.begin(), v.end(), 0.0), 1.0, 1e-9);
    right += (std::max_element(v.begin(), v.end()) - v.begin()) == 3 ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(right) / kFrames, 0.6, 0.03);
}

TEST(CategoryVectorOptions, NamesTheBrokenRule) {
  CategoryVectorOptions options;
  options.peak = 0.1;
  EXPECT_NE(options.Validate(8).message().find("peak"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
