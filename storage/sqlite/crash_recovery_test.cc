// A store process SIGKILLed in the middle of ingesting: on reopen the file is intact and every
// keyframe the commit callback acknowledged is there (the promise robots rely on).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>
#include <thread>

#include "storage/sqlite/sqlite_map_store.h"
#include "storage/sqlite/store_test_data.h"

namespace placegraph::storage::sqlite {
namespace {

constexpr const char* kRobots[] = {"r1", "r2"};

// The child: ingests keyframes 1, 2, ... for both robots until killed (or 60 s pass), writing
// one line "robot last_keyframe_id keyframes_stored" per robot per committed batch to `fd`.
[[noreturn]] void IngestUntilKilled(const std::string& path, int fd) {
  MapStoreOptions options = OptionsFor(path);
  options.max_batch_samples = 100;
  options.max_batch_delay = std::chrono::milliseconds(2);
  Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(options);
  if (!store.ok() || !(*store)->CreateMap("lab").ok()) _exit(2);
  (*store)->SetCommitCallback([fd](const CommittedBatch& batch) {
    for (const RobotProgress& robot : batch.robots) {
      char line[128];
      const int n = std::snprintf(line, sizeof line, "%s %llu %llu\n", robot.robot_id.c_str(),
                                  static_cast<unsigned long long>(robot.last_keyframe_id),
                                  static_cast<unsigned long long>(robot.keyframes_stored));
      if (write(fd, line, static_cast<size_t>(n)) != n) _exit(3);  // atomic: < PIPE_BUF
    }
  });
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (uint64_t id = 1; std::chrono::steady_clock::now() < give_up; ++id) {
    for (const char* robot : kRobots) {
      while ((*store)->EnqueueKeyframe(MakeKeyframe("lab", robot, id, 50)).code() ==
             ErrorCode::kUnavailable) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    }
  }
  _exit(4);  // the parent should have killed us long before
}

TEST(CrashRecovery, AcknowledgedKeyframesSurviveSigkillMidBatch) {
  TempDir dir;
  const std::string path = dir.File("crash.db");
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(pipe_fds[0]);
    IngestUntilKilled(path, pipe_fds[1]);
  }
  close(pipe_fds[1]);

  // Kill once 30 batches were acknowledged: the child is then mid-stream, with more queued.
  FILE* acks = fdopen(pipe_fds[0], "r");
  std::map<std::string, RobotProgress> acknowledged;
  char robot[64];
  unsigned long long last = 0, stored = 0;
  int lines = 0;
  bool killed = false;
  while (std::fscanf(acks, "%63s %llu %llu", robot, &last, &stored) == 3) {
    RobotProgress& progress = acknowledged[robot];
    progress.last_keyframe_id = std::max<uint64_t>(progress.last_keyframe_id, last);
    progress.keyframes_stored = std::max<uint64_t>(progress.keyframes_stored, stored);
    if (++lines == 60 && !killed) {
      // A moment later the writer is inside its next transaction, or between two.
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      kill(child, SIGKILL);
      killed = true;  // what is still in the pipe was acknowledged before the kill: read on
    }
  }
  fclose(acks);
  int wait_status = 0;
  ASSERT_EQ(waitpid(child, &wait_status, 0), child);
  ASSERT_TRUE(killed) << "the child stopped early, exit status " << WEXITSTATUS(wait_status);
  ASSERT_TRUE(WIFSIGNALED(wait_status));
  ASSERT_EQ(acknowledged.size(), 2u);

  {
    std::unique_ptr<Database> raw = Database::Open(path, OpenMode::kReadWrite).value();
    Result<Statement> check = raw->Prepare("PRAGMA integrity_check");
    ASSERT_TRUE(check.ok());
    ASSERT_TRUE(*check->Step());
    EXPECT_EQ(check->ColumnText(0), "ok");
  }

  Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(OptionsFor(path));
  ASSERT_TRUE(store.ok()) << store.status().ToString();
  Result<std::vector<core::Keyframe>> keyframes = (*store)->LoadKeyframes("lab");
  ASSERT_TRUE(keyframes.ok());
  std::map<std::string, std::vector<uint64_t>> ids;
  for (const core::Keyframe& keyframe : *keyframes) {
    ASSERT_EQ(keyframe.landmark_ids.size(), 50u);
    ids[keyframe.robot_id].push_back(keyframe.keyframe_id);
  }
  for (const auto& [name, progress] : acknowledged) {
    const std::vector<uint64_t>& stored_ids = ids[name];
    ASSERT_GE(stored_ids.size(), progress.last_keyframe_id) << name;
    for (uint64_t id = 1; id <= progress.last_keyframe_id; ++id) {
      ASSERT_EQ(stored_ids[id - 1], id) << name << " lost acknowledged keyframe " << id;
    }
    EXPECT_GE(stored_ids.size(), progress.keyframes_stored);
  }
  // The progress table committed with the keyframes: it matches them exactly.
  Result<std::vector<RobotProgress>> progress = (*store)->ListRobotProgress();
  ASSERT_TRUE(progress.ok());
  ASSERT_EQ(progress->size(), 2u);
  for (const RobotProgress& robot : *progress) {
    EXPECT_EQ(robot.keyframes_stored, ids[robot.robot_id].size());
    EXPECT_EQ(robot.last_keyframe_id, ids[robot.robot_id].back());
  }
}

}  // namespace
}  // namespace placegraph::storage::sqlite
