// `placegraph render|export|import-grid` run in placegraph-images (client/cli/image_commands.h):
// the user sees the same commands, help and errors, and `placegraph` itself loads no OpenCV.
#include <string>

#include <gtest/gtest.h>

#include "client/process/child_process.h"

namespace placegraph {
namespace {

process::RunResult RunCli(std::vector<std::string> args, const std::string& log) {
  args.insert(args.begin(), process::BinaryPath("client/cli/placegraph"));
  return process::Run(args, process::MakeTempDir("cli-image-" + log) + "/run");
}

TEST(CliImageCommandsTest, GlobalHelpListsTheImageCommands) {
  process::RunResult r = RunCli({"--help"}, "help");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line : {"render --map M --png OUT", "export --map M --format", "import-grid --map M"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " missing from:\n" << r.out;
  }
}

TEST(CliImageCommandsTest, CommandHelpComesFromTheImageProgram) {
  process::RunResult r = RunCli({"render", "--help"}, "render-help");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("usage: placegraph render"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--floorplan"), std::string::npos) << r.out;  // render's own flag
}

TEST(CliImageCommandsTest, UsageErrorsKeepTheirMessageAndExitCode) {
  process::RunResult r = RunCli({"export", "--format", "dot", "--out", "x.dot"}, "export-usage");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("export needs --map"), std::string::npos) << r.err;
  r = RunCli({"import-grid", "--map", "m"}, "import-grid-usage");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("import-grid needs FILE"), std::string::npos) << r.err;
}

TEST(CliImageCommandsTest, PlacegraphLoadsNoOpenCv) {
  // What `ldd placegraph` prints: the dynamic loader lists the libraries and runs nothing.
  process::RunResult r = process::Run(
      {"/usr/bin/env", "LD_TRACE_LOADED_OBJECTS=1", process::BinaryPath("client/cli/placegraph")},
      process::MakeTempDir("cli-image-ldd") + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("libfastrtps"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("libopencv"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace placegraph
