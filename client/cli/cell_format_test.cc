#include "client/cli/cell_format.h"

#include <gtest/gtest.h>

#include <limits>

namespace placegraph::cli {
namespace {

TEST(FormatFixed, RoundsToTheGivenDecimals) {
  EXPECT_EQ(FormatFixed(1.005, 1), "1.0");
  EXPECT_EQ(FormatFixed(2.456, 2), "2.46");
  EXPECT_EQ(FormatFixed(-0.5, 0), "-0");
  EXPECT_EQ(FormatFixed(std::numeric_limits<double>::quiet_NaN(), 2), "nan");
  EXPECT_EQ(FormatFixed(-std::numeric_limits<double>::infinity(), 2), "-inf");
}

TEST(FormatUtc, PrintsCalendarTimeInUtc) {
  EXPECT_EQ(FormatUtc(1'714'564'800'123'456'789), "2024-05-01 12:00:00");
  EXPECT_EQ(FormatUtc(-1), "1969-12-31 23:59:59");
  EXPECT_EQ(FormatUtc(0), "-");
}

TEST(FormatStampSeconds, KeepsMilliseconds) {
  EXPECT_EQ(FormatStampSeconds(12'345'600'000), "12.346");
  EXPECT_EQ(FormatStampSeconds(0), "0.000");
  EXPECT_EQ(FormatStampSeconds(-1'500'000'000), "-1.500");
  EXPECT_EQ(FormatStampSeconds(std::numeric_limits<int64_t>::min()), "-9223372036.855");
}

TEST(FormatDuration, PicksTheTwoLargestUnits) {
  EXPECT_EQ(FormatDuration(42.9), "42s");
  EXPECT_EQ(FormatDuration(303), "5m 03s");
  EXPECT_EQ(FormatDuration(2 * 3600 + 7 * 60 + 59), "2h 07m");
  EXPECT_EQ(FormatDuration(3 * 86400 + 4 * 3600), "3d 04h");
}

}  // namespace
}  // namespace placegraph::cli
