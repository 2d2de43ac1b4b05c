// The prior junctions handler over a real SQLite store: a good prior is stored (its map created)
// and the junctions handler lists it; each broken rule is refused by name, counted, and stores nothing.
#include "service/daemon/prior_junctions_handler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "client/process/child_process.h"
#include "service/core/junction_graph.h"
#include "service/daemon/junctions_handler.h"
#include "storage/sqlite/sqlite_map_store.h"

namespace placegraph::daemon {
namespace {

core::ImportPriorRequest TwoForks() {
  core::ImportPriorRequest request;
  request.map_id = "office";
  request.source = "office.yaml";
  request.junctions = {{core::JunctionType::kT, 1.0, 2.0}, {core::JunctionType::kEnd, 9.0, 2.0}};
  request.corridors = {{0, 1, 8.0, 1.8}};
  return request;
}

class PriorJunctionsHandlerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    storage::MapStoreOptions options;
    options.path = dir_ + "/map.db";
    auto opened = storage::sqlite::SqliteMapStore::Open(options);
    ASSERT_TRUE(opened.ok()) << opened.status().ToString();
    store_ = std::move(*opened);
  }
  void TearDown() override {
    store_.reset();
    process::RemoveTree(dir_);
  }

  std::string dir_ = process::MakeTempDir("prior-junctions-handler");
  std::unique_ptr<storage::sqlite::SqliteMapStore> store_;
};

TEST_F(PriorJunctionsHandlerTest, APriorIsStoredAndListedAsPrior) {
  PriorJunctionsHandler handler(store_.get());
  const core::ImportPriorReply reply = handler.Handle(TwoForks());
  ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
  EXPECT_EQ(reply.junctions, 2u);
  EXPECT_EQ(reply.corridors, 1u);
  const core::JunctionsReply listed = JunctionsHandler(store_.get()).Handle({"office"});
  ASSERT_TRUE(listed.status.ok()) << listed.status.ToString();
  ASSERT_EQ(listed.junctions.size(), 2u);
  EXPECT_EQ(listed.junctions[0].junction_id, core::kPriorIdBase + 1);
  EXPECT_EQ(listed.junctions[0].origin, core::JunctionOrigin::kPrior);
  ASSERT_EQ(listed.edges.size(), 1u);
  EXPECT_DOUBLE_EQ(listed.edges[0].width_m, 1.8);
  EXPECT_EQ(listed.junction_count, 2u);
}

TEST_F(PriorJunctionsHandlerTest, EachBrokenRuleIsRefusedByNameAndStoresNothing) {
  PriorJunctionsHandler handler(store_.get());
  struct Case {
    const char* rule;
    void (*Break)(core::ImportPriorRequest&);
  };
  const Case cases[] = {
      {"map id", [](core::ImportPriorRequest& r) { r.map_id.clear(); }},
      {"type NONE", [](core::ImportPriorRequest& r) { r.junctions[1].type = core::JunctionType::kNone; }},
      {"position", [](core::ImportPriorRequest& r) { r.junctions[0].x = std::nan(""); }},
      {"does not hold", [](core::ImportPriorRequest& r) { r.corridors[0].to_index = 5; }},
      {"from_index < to_index", [](core::ImportPriorRequest& r) { std::swap(r.corridors[0].from_index, r.corridors[0].to_index); }},
      {"width", [](core::ImportPriorRequest& r) { r.corridors[0].width_m = -1.0; }},
  };
  uint64_t refused = 0;
  for (const Case& c : cases) {
    core::ImportPriorRequest request = TwoForks();
    c.Break(request);
    const core::ImportPriorReply reply = handler.Handle(request);
    EXPECT_EQ(reply.status.code(), ErrorCode::kInvalidArgument) << c.rule;
    EXPECT_NE(reply.status.message().find(c.rule), std::string::npos) << reply.status.message();
    EXPECT_EQ(handler.rejected(), ++refused);
  }
  auto maps = store_->ListMaps();
  ASSERT_TRUE(maps.ok());
  EXPECT_TRUE(maps->empty()) << "no refused prior created its map";
}

}  // namespace
}  // namespace placegraph::daemon
