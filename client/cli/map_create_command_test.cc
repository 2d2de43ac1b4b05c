#include <gtest/gtest.h>

#include "client/cli/command_interface.h"
#include "client/cli/printed_reply.h"

namespace placegraph::cli {
namespace {

core::MapQueryReply Existing() {
  core::MapQueryReply reply;
  reply.status = Status(ErrorCode::kAlreadyExists, "map 'lab' exists");
  return reply;
}

TEST(MapCreateCommand, NewMapIsReportedCreated) {
  EXPECT_EQ(PrintedReply(*CreateMapCreateCommand(), {}, {"lab"}), "created map lab\n");
  EXPECT_EQ(PrintedReply(*CreateMapCreateCommand(), {}, {"lab", "--json"}),
            "{\"map_id\":\"lab\",\"created\":true}\n");
}

TEST(MapCreateCommand, ExistingMapIsReportedAsExisting) {
  EXPECT_EQ(PrintedReply(*CreateMapCreateCommand(), Existing(), {"lab"}), "map lab exists\n");
  EXPECT_EQ(PrintedReply(*CreateMapCreateCommand(), Existing(), {"--json", "lab"}),
            "{\"map_id\":\"lab\",\"created\":false}\n");
}

TEST(MapCreateCommand, OnlyAlreadyExistsCountsAsSuccess) {
  const auto command = CreateMapCreateCommand();
  EXPECT_TRUE(Typed(*command).TreatsAsSuccess(ErrorCode::kAlreadyExists));
  EXPECT_FALSE(Typed(*command).TreatsAsSuccess(ErrorCode::kInvalidArgument));
  EXPECT_FALSE(Typed(*command).TreatsAsSuccess(ErrorCode::kTimeout));
}

TEST(MapCreateCommand, ABadCategoryListIsAUsageErrorBeforeAnyQuery) {
  const auto command = CreateMapCreateCommand();
  EXPECT_TRUE(command->CheckArguments(ParsedFlags(*command, {"lab", "--categories", "office,lab"})).ok());
  const Status bad = command->CheckArguments(
      ParsedFlags(*command, {"lab", "--categories", "office,lab", "--category-prior", "kitchen=0.5"}));
  EXPECT_EQ(bad.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(bad.message().find("'kitchen'"), std::string::npos) << bad.message();
}

}  // namespace
}  // namespace placegraph::cli
