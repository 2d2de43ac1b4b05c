#include "client/process/child_process.h"

#include <signal.h>

#include <filesystem>

#include <gtest/gtest.h>

namespace placegraph::process {
namespace {

class ChildProcessTest : public ::testing::Test {
 protected:
  void TearDown() override { RemoveTree(dir_); }
  const std::string dir_ = MakeTempDir("placegraph-child-process");
};

TEST_F(ChildProcessTest, RunGivesTheExitCodeAndBothOutputs) {
  RunResult r = process::Run({"/bin/sh", "-c", "echo out; echo err >&2; exit 3"}, dir_ + "/sh");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
}

TEST_F(ChildProcessTest, AProgramThatCannotStartExitsWith127) {
  RunResult r = process::Run({dir_ + "/no-such-program"}, dir_ + "/missing");
  EXPECT_EQ(r.exit_code, 127);
}

TEST_F(ChildProcessTest, WaitGivesUpOnARunningChildAndASignalEndsIt) {
  ChildProcess sleeper({"/bin/sleep", "30"}, dir_ + "/sleep");
  EXPECT_EQ(sleeper.Wait(std::chrono::milliseconds(50)), std::nullopt);
  EXPECT_TRUE(sleeper.Running());
  sleeper.Signal(SIGTERM);
  EXPECT_EQ(sleeper.Wait(std::chrono::seconds(5)), 128 + SIGTERM);
  EXPECT_FALSE(sleeper.Running());
}

TEST(TempDir, MakeTempDirGivesAFreshFolderThatRemoveTreeRemoves) {
  const std::string a = MakeTempDir("placegraph-child-process-dir");
  const std::string b = MakeTempDir("placegraph-child-process-dir");
  ASSERT_FALSE(a.empty());
  EXPECT_NE(a, b);
  EXPECT_TRUE(std::filesystem::is_directory(a));
  RemoveTree(a);
  RemoveTree(b);
  EXPECT_FALSE(std::filesystem::exists(a));
}

}  // namespace
}  // namespace placegraph::process
