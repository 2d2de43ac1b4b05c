#include <gtest/gtest.h>

#include "client/cli/printed_reply.h"
#include "service/options/config_file.h"

namespace placegraph::cli {
namespace {

core::ConfigReply TwoOptions() {
  core::ConfigReply reply;
  reply.entries = {{"db", "/var/lib/placegraph/map.db", "SQLite map database"},
                   {"segmenter.st360.change.th", "0.5", ""}};
  return reply;
}

TEST(ConfigCommand, PrintsAConfigFileInTheDaemonsOrder) {
  EXPECT_EQ(PrintedReply(*CreateConfigCommand(), TwoOptions(), {}),
            "db = /var/lib/placegraph/map.db  # SQLite map database\n"
            "segmenter.st360.change.th = 0.5\n");
}

TEST(ConfigCommand, JsonListsEveryKeyValueAndComment) {
  EXPECT_EQ(PrintedReply(*CreateConfigCommand(), TwoOptions(), {"--json"}),
            "{\"options\":[{\"key\":\"db\",\"value\":\"/var/lib/placegraph/map.db\","
            "\"comment\":\"SQLite map database\"},{\"key\":\"segmenter.st360.change.th\","
            "\"value\":\"0.5\",\"comment\":\"\"}]}\n");
}

TEST(ConfigCommand, WhatItPrintsReadsBackAsAConfigFile) {
  const std::string text = PrintedReply(*CreateConfigCommand(), TwoOptions(), {});
  Result<std::vector<options::ConfigSetting>> settings =
      options::ParseConfigText(text, "placegraph config");
  ASSERT_TRUE(settings.ok()) << settings.status().ToString();
  ASSERT_EQ(settings->size(), 2u);
  EXPECT_EQ((*settings)[0].key, "db");
  EXPECT_EQ((*settings)[0].value, "/var/lib/placegraph/map.db");
  EXPECT_EQ((*settings)[1].key, "segmenter.st360.change.th");
  EXPECT_EQ((*settings)[1].value, "0.5");
}

TEST(ConfigCommand, NoOptionsPrintsNothing) {
  EXPECT_EQ(PrintedReply(*CreateConfigCommand(), core::ConfigReply{}, {}), "");
}

}  // namespace
}  // namespace placegraph::cli
