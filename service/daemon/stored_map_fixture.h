// The fixture of the query handlers' tests: a real SQLite store on a temporary file holding map
// "floor", and Commit() to write a mapping update through it. The file goes when the test ends.
#ifndef PLACEGRAPH_SERVICE_DAEMON_STORED_MAP_FIXTURE_H_
#define PLACEGRAPH_SERVICE_DAEMON_STORED_MAP_FIXTURE_H_

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "client/process/child_process.h"
#include "storage/sqlite/sqlite_map_store.h"

namespace placegraph::daemon {

class StoredMapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    storage::MapStoreOptions options;
    options.path = dir_ + "/map.db";
    auto opened = storage::sqlite::SqliteMapStore::Open(options);
    ASSERT_TRUE(opened.ok()) << opened.status().ToString();
    store_ = std::move(*opened);
    ASSERT_TRUE(store_->CreateMap("floor").ok());
  }

  // A derived TearDown drops its handler first, then calls this.
  void TearDown() override {
    if (store_) store_->Close();
    process::RemoveTree(dir_);
  }

  void Commit(storage::PlaceGraphUpdate update) {
    ASSERT_TRUE(store_->EnqueuePlaceGraphUpdate(std::move(update)).ok());
    ASSERT_TRUE(store_->Flush().ok());
  }

  const std::string dir_ = process::MakeTempDir("placegraph-handler");
  std::unique_ptr<storage::sqlite::SqliteMapStore> store_;
};

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_STORED_MAP_FIXTURE_H_
