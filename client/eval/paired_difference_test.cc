#include "client/eval/paired_difference.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace placegraph::eval {
namespace {

TEST(PairedDifference, MeanAndStandardErrorOfTheDifferences) {
  // Differences 0.1, 0.3, 0.2, 0.0: mean 0.15, sample sd sqrt(0.05 / 3), se that / 2.
  const std::vector<double> a = {0.2, 0.5, 0.4, 0.1};
  const std::vector<double> b = {0.1, 0.2, 0.2, 0.1};
  const PairedDifference d = Pair(a, b);
  EXPECT_EQ(d.n, 4);
  EXPECT_NEAR(d.mean_a, 0.3, 1e-12);
  EXPECT_NEAR(d.mean_b, 0.15, 1e-12);
  EXPECT_NEAR(d.mean, 0.15, 1e-12);
  EXPECT_NEAR(d.standard_error, std::sqrt(0.05 / 3.0) / 2.0, 1e-12);
  EXPECT_NEAR(d.z(), 0.15 / (std::sqrt(0.05 / 3.0) / 2.0), 1e-9);
}

TEST(PairedDifference, PairingRemovesWhatTheSeedsShare) {
  // The seeds spread both widely; b is always a by 0.5 lower: no spread is left to the difference.
  const std::vector<double> a = {0.0, 1.0, 5.0};
  const std::vector<double> b = {-0.5, 0.5, 4.5};
  const PairedDifference d = Pair(a, b);
  EXPECT_EQ(d.mean, 0.5);
  EXPECT_EQ(d.standard_error, 0.0);
  EXPECT_EQ(d.z(), 0.0);
}

TEST(PairedDifference, OneRunHasNoStandardErrorAndNoneHasNoMean) {
  const std::vector<double> one_a = {0.3}, one_b = {0.1};
  const PairedDifference one = Pair(one_a, one_b);
  EXPECT_EQ(one.n, 1);
  EXPECT_NEAR(one.mean, 0.2, 1e-12);
  EXPECT_EQ(one.standard_error, 0.0);
  const PairedDifference none = Pair(std::vector<double>{}, std::vector<double>{});
  EXPECT_EQ(none.n, 0);
  EXPECT_EQ(none.mean, 0.0);
}

}  // namespace
}  // namespace placegraph::eval
