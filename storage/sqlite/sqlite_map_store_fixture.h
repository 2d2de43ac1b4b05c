// The fixture of the SqliteMapStore tests: a store on a file in a temporary folder, and a log
// of the batches its commit callback reported. Included by the store's *_test.cc files.
#ifndef PLACEGRAPH_STORAGE_SQLITE_SQLITE_MAP_STORE_FIXTURE_H_
#define PLACEGRAPH_STORAGE_SQLITE_SQLITE_MAP_STORE_FIXTURE_H_

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "storage/sqlite/sqlite_map_store.h"
#include "storage/sqlite/store_test_data.h"

namespace placegraph::storage::sqlite {

// Records every CommittedBatch the writer reports.
class CommitLog {
 public:
  std::function<void(const CommittedBatch&)> Callback() {
    return [this](const CommittedBatch& batch) {
      std::lock_guard<std::mutex> lock(mutex_);
      batches_.push_back(batch);
      changed_.notify_all();
    };
  }
  std::vector<CommittedBatch> batches() {
    std::lock_guard<std::mutex> lock(mutex_);
    return batches_;
  }
  bool WaitForBatches(size_t count, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return batches_.size() >= count; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<CommittedBatch> batches_;
};

class SqliteMapStoreTest : public ::testing::Test {
 protected:
  std::unique_ptr<SqliteMapStore> Open(MapStoreOptions options, SqliteTuning tuning = {}) {
    Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(options, tuning);
    EXPECT_TRUE(store.ok()) << store.status().ToString();
    if (!store.ok()) return nullptr;
    (*store)->SetCommitCallback(log_.Callback());
    return std::move(*store);
  }
  std::unique_ptr<SqliteMapStore> OpenWithMap(MapStoreOptions options) {
    std::unique_ptr<SqliteMapStore> store = Open(options);
    EXPECT_TRUE(store->CreateMap("lab").ok());
    return store;
  }
  std::unique_ptr<Database> RawConnection() {
    return Database::Open(path_, OpenMode::kReadWrite).value();
  }

  TempDir dir_;
  const std::string path_ = dir_.File("store.db");
  CommitLog log_;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_SQLITE_MAP_STORE_FIXTURE_H_
