#include "service/options/config_file.h"

#include <gtest/gtest.h>

namespace placegraph::options {
namespace {

TEST(ParseConfigText, ReadsKeysAndValuesTrimmedWithTheirLines) {
  auto settings = ParseConfigText("# a comment\n\n  domain =  7  \nsegmenter.st360.change.th=0.3 # why\n", "a.conf");
  ASSERT_TRUE(settings.ok()) << settings.status().message();
  ASSERT_EQ(settings->size(), 2u);
  EXPECT_EQ((*settings)[0].key, "domain");
  EXPECT_EQ((*settings)[0].value, "7");
  EXPECT_EQ((*settings)[0].where, "a.conf:3");
  EXPECT_EQ((*settings)[1].key, "segmenter.st360.change.th");
  EXPECT_EQ((*settings)[1].value, "0.3");
  EXPECT_EQ((*settings)[1].where, "a.conf:4");
}

TEST(ParseConfigText, AnEmptyValueIsAValue) {
  auto settings = ParseConfigText("db =\n", "a.conf");
  ASSERT_TRUE(settings.ok());
  EXPECT_EQ((*settings)[0].value, "");
}

TEST(ParseConfigText, ALineWithoutKeyAndValueNamesItsLine) {
  auto settings = ParseConfigText("domain = 1\njust words\n", "a.conf");
  ASSERT_FALSE(settings.ok());
  EXPECT_EQ(settings.status().message(), "a.conf:2: expected `key = value`");
  EXPECT_EQ(ParseConfigText("= 3\n", "b.conf").status().message(), "b.conf:1: expected `key = value`");
}

TEST(ReadConfigFile, AMissingFileIsNamed) {
  auto settings = ReadConfigFile("/nonexistent/placegraphd.conf");
  ASSERT_FALSE(settings.ok());
  EXPECT_NE(settings.status().message().find("/nonexistent/placegraphd.conf"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::options
