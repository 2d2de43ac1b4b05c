#include "client/cli/command_runner.h"

#include <gtest/gtest.h>

#include <sstream>

namespace placegraph::cli {
namespace {

// What the user sees from one `placegraph ...` invocation.
struct Invocation {
  int exit_code = -1;
  std::string out;
  std::string err;
};

Invocation Placegraph(const std::vector<std::string>& args) {
  std::vector<std::unique_ptr<CommandInterface>> commands;
  commands.push_back(CreateStatusCommand());
  commands.push_back(CreateMapsCommand());
  commands.push_back(CreateMapCreateCommand());
  commands.push_back(CreateKeyframesCommand());
  std::ostringstream out, err;
  Invocation invocation;
  invocation.exit_code = RunCommandLine(commands, args, out, err);
  invocation.out = out.str();
  invocation.err = err.str();
  return invocation;
}

TEST(RunCommandLine, HelpListsEveryCommandOnStdout) {
  const Invocation run = Placegraph({"--help"});
  EXPECT_EQ(run.exit_code, kExitOk);
  for (const char* synopsis : {"status [--map M]", "maps", "map create NAME",
                               "keyframes --map M --robot R [--tail N]", "--domain N", "--json"}) {
    EXPECT_NE(run.out.find(synopsis), std::string::npos) << synopsis << "\n" << run.out;
  }
  EXPECT_EQ(run.err, "");
}

TEST(RunCommandLine, CommandHelpShowsItsOwnFlags) {
  const Invocation run = Placegraph({"keyframes", "--help"});
  EXPECT_EQ(run.exit_code, kExitOk);
  EXPECT_NE(run.out.find("--tail N"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("(default 20)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("--timeout MS"), std::string::npos) << run.out;
}

TEST(RunCommandLine, NoCommandIsAUsageError) {
  const Invocation run = Placegraph({});
  EXPECT_EQ(run.exit_code, kExitNoAnswerOrUsage);
  EXPECT_NE(run.err.find("usage: placegraph"), std::string::npos);
  EXPECT_EQ(run.out, "");
}

TEST(RunCommandLine, UnknownCommandIsNamed) {
  const Invocation run = Placegraph({"stauts"});
  EXPECT_EQ(run.exit_code, kExitNoAnswerOrUsage);
  EXPECT_EQ(run.err.rfind("placegraph: unknown command 'stauts'\n", 0), 0u) << run.err;
}

TEST(RunCommandLine, GroupWordAloneAsksForItsSubcommand) {
  const Invocation run = Placegraph({"map"});
  EXPECT_EQ(run.exit_code, kExitNoAnswerOrUsage);
  EXPECT_NE(run.err.find("placegraph map create NAME"), std::string::npos) << run.err;
}

TEST(RunCommandLine, UnknownFlagIsAUsageErrorNamingIt) {
  const Invocation run = Placegraph({"maps", "--domian", "3"});
  EXPECT_EQ(run.exit_code, kExitNoAnswerOrUsage);
  EXPECT_EQ(run.err.rfind("placegraph: unknown flag --domian\n", 0), 0u) << run.err;
  EXPECT_NE(run.err.find("usage: placegraph maps"), std::string::npos) << run.err;
}

TEST(RunCommandLine, FlagOfAnotherCommandIsUnknown) {
  EXPECT_EQ(Placegraph({"maps", "--tail", "3"}).exit_code, kExitNoAnswerOrUsage);
}

TEST(RunCommandLine, MissingOrExtraPositionalArgumentsAreUsageErrors) {
  const Invocation missing = Placegraph({"map", "create"});
  EXPECT_EQ(missing.exit_code, kExitNoAnswerOrUsage);
  EXPECT_EQ(missing.err.rfind("placegraph: map create needs NAME\n", 0), 0u) << missing.err;

  const Invocation extra = Placegraph({"map", "create", "a", "b"});
  EXPECT_EQ(extra.exit_code, kExitNoAnswerOrUsage);
  EXPECT_EQ(extra.err.rfind("placegraph: unexpected argument 'b'\n", 0), 0u) << extra.err;

  EXPECT_EQ(Placegraph({"status", "lab"}).exit_code, kExitNoAnswerOrUsage);
}

TEST(RunCommandLine, MissingRequiredFlagIsAUsageError) {
  const Invocation run = Placegraph({"keyframes", "--robot", "r1"});
  EXPECT_EQ(run.exit_code, kExitNoAnswerOrUsage);
  EXPECT_EQ(run.err.rfind("placegraph: keyframes needs --map\n", 0), 0u) << run.err;
}

TEST(RunCommandLine, BadFlagValueIsAUsageError) {
  EXPECT_EQ(Placegraph({"maps", "--dds", "opendds"}).exit_code, kExitNoAnswerOrUsage);
  EXPECT_EQ(Placegraph({"maps", "--timeout", "0"}).exit_code, kExitNoAnswerOrUsage);
  EXPECT_EQ(Placegraph({"maps", "--domain", "233"}).exit_code, kExitNoAnswerOrUsage);
}

// A real DDS participant (loopback profile from the test environment) on a domain where no
// placegraphd runs: the user must be told that nobody answered, with exit status 2.
TEST(RunCommandLine, NoDaemonAnsweringExitsTwoNamingDomainAndTimeout) {
  const Invocation run = Placegraph({"maps", "--domain", "201", "--timeout", "300", "--json"});
  EXPECT_EQ(run.exit_code, kExitNoAnswerOrUsage) << run.err;
  EXPECT_EQ(run.err,
            "placegraph: no placegraphd answered on domain 201 within 300 ms (is it running? same "
            "--domain/--dds?)\n");
  EXPECT_EQ(run.out, "");
}

}  // namespace
}  // namespace placegraph::cli
