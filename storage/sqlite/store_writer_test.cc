// The writer thread: batching, the commit callback, back-pressure, failures, Close, the WAL.
#include <gtest/gtest.h>

#include <filesystem>
#include <future>
#include <thread>

#include "storage/sqlite/sqlite_map_store.h"
#include "storage/sqlite/sqlite_map_store_fixture.h"

namespace placegraph::storage::sqlite {
namespace {

using std::chrono::milliseconds;

TEST_F(SqliteMapStoreTest, CommitCallbackReportsPerRobotTotals) {
  MapStoreOptions options = OptionsFor(path_);
  options.max_batch_delay = milliseconds(10'000);  // only Flush() cuts the batch
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(options);
  for (uint64_t id : {1, 2, 5})
    ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", id)).ok());
  for (uint64_t id : {3, 4})
    ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r2", id)).ok());
  ASSERT_TRUE(store->Flush().ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r2", 9)).ok());
  ASSERT_TRUE(store->Flush().ok());

  std::vector<CommittedBatch> batches = log_.batches();
  ASSERT_EQ(batches.size(), 2u);
  EXPECT_EQ(batches[0].keyframes, 5u);
  ASSERT_EQ(batches[0].robots.size(), 2u);
  EXPECT_EQ(batches[0].robots[0].robot_id, "r1");
  EXPECT_EQ(batches[0].robots[0].last_keyframe_id, 5u);
  EXPECT_EQ(batches[0].robots[0].keyframes_stored, 3u);
  EXPECT_EQ(batches[0].robots[1].robot_id, "r2");
  EXPECT_EQ(batches[0].robots[1].last_keyframe_id, 4u);
  EXPECT_EQ(batches[0].robots[1].keyframes_stored, 2u);
  ASSERT_EQ(batches[1].robots.size(), 1u);  // only the robots the batch touched
  EXPECT_EQ(batches[1].robots[0].robot_id, "r2");
  EXPECT_EQ(batches[1].robots[0].last_keyframe_id, 9u);
  EXPECT_EQ(batches[1].robots[0].keyframes_stored, 3u);

  Result<std::vector<RobotProgress>> progress = store->ListRobotProgress();
  ASSERT_EQ(progress->size(), 2u);
  EXPECT_EQ((*progress)[1].keyframes_stored, 3u);
  EXPECT_EQ((*progress)[1].last_keyframe_id, 9u);
}

TEST_F(SqliteMapStoreTest, BatchesHoldAtMostMaxBatchSamples) {
  MapStoreOptions options = OptionsFor(path_);
  options.max_batch_samples = 10;
  options.max_batch_delay = milliseconds(10'000);
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(options);
  for (uint64_t id = 1; id <= 35; ++id) {
    ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", id, 5)).ok());
  }
  // Three full batches go without waiting for the delay; the Flush cuts the last 5.
  ASSERT_TRUE(log_.WaitForBatches(3, milliseconds(5000)));
  ASSERT_TRUE(store->Flush().ok());
  std::vector<CommittedBatch> batches = log_.batches();
  ASSERT_EQ(batches.size(), 4u);
  EXPECT_EQ(batches[0].samples, 10u);
  EXPECT_EQ(batches[2].robots[0].keyframes_stored, 30u);
  EXPECT_EQ(batches[3].samples, 5u);
  EXPECT_EQ(batches[3].robots[0].keyframes_stored, 35u);
}

TEST_F(SqliteMapStoreTest, BatchCommitsAfterMaxDelayWithoutFlush) {
  MapStoreOptions options = OptionsFor(path_);
  options.max_batch_delay = milliseconds(30);
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(options);
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  ASSERT_TRUE(log_.WaitForBatches(1, milliseconds(5000)));
  EXPECT_EQ(log_.batches()[0].robots[0].last_keyframe_id, 1u);
}

// max-batch-delay-ms = 0 is allowed: the writer commits what is queued as soon as it is free,
// without waiting (and without spinning: it still sleeps until a sample comes).
TEST_F(SqliteMapStoreTest, ZeroDelayCommitsWithoutWaitingForMore) {
  MapStoreOptions options = OptionsFor(path_);
  options.max_batch_delay = milliseconds(0);
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(options);
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  ASSERT_TRUE(log_.WaitForBatches(1, milliseconds(5000)));
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 2)).ok());
  ASSERT_TRUE(log_.WaitForBatches(2, milliseconds(5000)));
  EXPECT_EQ(log_.batches()[1].robots[0].last_keyframe_id, 2u);
}

TEST_F(SqliteMapStoreTest, FullQueueIsRefusedAsUnavailable) {
  MapStoreOptions options = OptionsFor(path_);
  options.max_batch_samples = 2;
  options.max_queue_samples = 4;
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(options);
  // The writer is held inside the commit callback of its first batch.
  std::mutex mutex;
  std::condition_variable cv;
  bool writer_held = false, release = false;
  store->SetCommitCallback([&](const CommittedBatch&) {
    std::unique_lock<std::mutex> lock(mutex);
    writer_held = true;
    cv.notify_all();
    cv.wait(lock, [&] { return release; });
  });
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 2)).ok());
  {
    std::unique_lock<std::mutex> lock(mutex);
    ASSERT_TRUE(cv.wait_for(lock, milliseconds(5000), [&] { return writer_held; }));
  }
  for (uint64_t id = 3; id <= 6; ++id)
    ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", id)).ok());
  Status full = store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 7));
  EXPECT_EQ(full.code(), ErrorCode::kUnavailable);
  EXPECT_EQ(full.message(), "store queue full");
  {
    std::lock_guard<std::mutex> lock(mutex);
    release = true;
  }
  cv.notify_all();
  ASSERT_TRUE(store->Flush().ok());
  EXPECT_EQ((*store->ListRobotProgress())[0].keyframes_stored, 6u);
}

TEST_F(SqliteMapStoreTest, FailedBatchIsRolledBackAndTheWriterGoesOn) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  store = nullptr;
  store = Open(OptionsFor(path_), SqliteTuning{.busy_timeout = milliseconds(50)});
  std::unique_ptr<Database> other = RawConnection();
  ASSERT_TRUE(other->BeginImmediate().ok());  // another process holds the write lock
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  Status failed = store->Flush();
  EXPECT_EQ(failed.code(), ErrorCode::kUnavailable) << failed.ToString();
  EXPECT_NE(failed.message().find("locked"), std::string::npos) << failed.message();
  EXPECT_TRUE(log_.batches().empty());  // nothing was acknowledged
  // Reads go on while the file is write-locked.
  EXPECT_TRUE(store->ListMaps().ok());
  other->Rollback();

  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 2)).ok());
  ASSERT_TRUE(store->Flush().ok());
  ASSERT_EQ(log_.batches().size(), 1u);
  EXPECT_EQ(log_.batches()[0].robots[0].keyframes_stored, 1u);
  Result<std::vector<core::Keyframe>> loaded = store->LoadKeyframes("lab");
  ASSERT_EQ(loaded->size(), 1u);
  EXPECT_EQ((*loaded)[0].keyframe_id, 2u);  // keyframe 1 stays unacknowledged for a resend
}

TEST_F(SqliteMapStoreTest, CloseCommitsWhatIsQueuedThenRefuses) {
  MapStoreOptions options = OptionsFor(path_);
  options.max_batch_delay = milliseconds(60'000);
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(options);
  for (uint64_t id = 1; id <= 100; ++id)
    ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", id, 10)).ok());
  ASSERT_TRUE(store->Close().ok());
  EXPECT_TRUE(store->Close().ok());  // idempotent
  EXPECT_EQ(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 101)).code(), ErrorCode::kUnavailable);
  EXPECT_EQ(store->CreateMap("annex").code(), ErrorCode::kUnavailable);
  EXPECT_EQ(store->ListMaps().status().code(), ErrorCode::kUnavailable);
  store = nullptr;

  store = Open(OptionsFor(path_));
  EXPECT_EQ(store->LoadKeyframes("lab")->size(), 100u);
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 100)).ok());  // a resend
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 101)).ok());
  ASSERT_TRUE(store->Flush().ok());
  EXPECT_EQ(log_.batches().back().robots[0].keyframes_stored, 101u);
}

TEST_F(SqliteMapStoreTest, CommitCallbackMayCreateMapsButNotFlush) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  Status created, flushed;
  store->SetCommitCallback([&](const CommittedBatch&) {
    created = store->CreateMap("annex");
    flushed = store->Flush();
  });
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  ASSERT_TRUE(store->Flush().ok());
  EXPECT_TRUE(created.ok()) << created.ToString();
  EXPECT_EQ(flushed.code(), ErrorCode::kFailedPrecondition);
  EXPECT_EQ(store->ListMaps()->size(), 2u);
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("annex", "r1", 1)).ok());  // the writer knows it
  ASSERT_TRUE(store->Flush().ok());
  EXPECT_EQ(store->LoadKeyframes("annex")->size(), 1u);
}

// The ingest layer calls CreateMap holding the lock its commit callback takes: CreateMap must
// not wait for a writer thread that is blocked in that callback.
TEST_F(SqliteMapStoreTest, CreateMapDoesNotWaitForAWriterBlockedInItsCallback) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  std::mutex ingest_mutex;
  std::unique_lock<std::mutex> ingest_lock(ingest_mutex);
  std::promise<void> in_callback;
  store->SetCommitCallback([&](const CommittedBatch&) {
    in_callback.set_value();
    std::lock_guard<std::mutex> lock(ingest_mutex);
  });
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  in_callback.get_future().wait();
  std::future<Status> created =
      std::async(std::launch::async, [&] { return store->CreateMap("annex"); });
  ASSERT_EQ(created.wait_for(std::chrono::seconds(5)), std::future_status::ready);
  EXPECT_TRUE(created.get().ok());
  EXPECT_TRUE(store->HasKeyframe("lab", "r1", 1).value());  // reads go on too
  ingest_lock.unlock();
  ASSERT_TRUE(store->Flush().ok());
}

TEST_F(SqliteMapStoreTest, CheckpointsKeepTheWalSmallWhileIngesting) {
  MapStoreOptions options = OptionsFor(path_);
  options.max_batch_samples = 100;
  SqliteTuning tuning;
  tuning.checkpoint_trigger_pages = 16;  // 256 KiB
  tuning.wal_limit_pages = 64;           // 1 MiB
  std::unique_ptr<SqliteMapStore> store = Open(options, tuning);
  ASSERT_TRUE(store->CreateMap("lab").ok());
  // About 25 MiB of keyframes (200 landmarks with descriptors each).
  for (uint64_t id = 1; id <= 3000; ++id) {
    Status s;
    while ((s = store->EnqueueKeyframe(MakeKeyframe("lab", "r1", id))).code() ==
           ErrorCode::kUnavailable) {
      std::this_thread::sleep_for(milliseconds(1));
    }
    ASSERT_TRUE(s.ok()) << s.ToString();
  }
  ASSERT_TRUE(store->Flush().ok());
  const auto wal_bytes = std::filesystem::file_size(path_ + "-wal");
  const auto file_bytes = std::filesystem::file_size(path_);
  EXPECT_LT(wal_bytes, 8u << 20) << "the WAL grew with the data instead of being checkpointed";
  EXPECT_GT(file_bytes, 20u << 20) << "the keyframes did not reach the database file";
  EXPECT_EQ((*store->ListRobotProgress())[0].keyframes_stored, 3000u);
}

}  // namespace
}  // namespace placegraph::storage::sqlite
