#include "service/options/flags.h"

#include <gtest/gtest.h>

namespace placegraph::options {
namespace {

// The flags of `placegraph keyframes` plus the common ones, as a user meets them.
Flags KeyframesFlags() {
  Flags flags;
  flags.DefineInt("domain", 0, 0, 232, "N", "DDS domain id");
  flags.DefineChoice("dds", "fastdds", {"fastdds", "cyclonedds"}, "DDS implementation");
  flags.DefineBool("json", "print JSON");
  flags.DefineBool("help", "show help");
  flags.DefineString("map", "", "M", "map id");
  flags.DefineInt("tail", 20, 1, 100000, "N", "how many");
  return flags;
}

TEST(Flags, DefaultsHoldWhenNothingIsGiven) {
  Flags flags = KeyframesFlags();
  ASSERT_TRUE(flags.Parse({}).ok());
  EXPECT_EQ(flags.GetInt("domain"), 0);
  EXPECT_EQ(flags.GetString("dds"), "fastdds");
  EXPECT_FALSE(flags.GetBool("json"));
  EXPECT_EQ(flags.GetString("map"), "");
  EXPECT_EQ(flags.GetInt("tail"), 20);
  EXPECT_FALSE(flags.WasSet("tail"));
}

TEST(Flags, ValueAsNextArgumentOrAfterEquals) {
  Flags flags = KeyframesFlags();
  ASSERT_TRUE(flags.Parse({"--domain", "7", "--map=lab", "--tail=5", "--dds", "cyclonedds"}).ok());
  EXPECT_EQ(flags.GetInt("domain"), 7);
  EXPECT_EQ(flags.GetString("map"), "lab");
  EXPECT_EQ(flags.GetInt("tail"), 5);
  EXPECT_EQ(flags.GetString("dds"), "cyclonedds");
  EXPECT_TRUE(flags.WasSet("tail"));
}

TEST(Flags, EqualsKeepsTheRestOfTheValueVerbatim) {
  Flags flags = KeyframesFlags();
  ASSERT_TRUE(flags.Parse({"--map=a=b c"}).ok());
  EXPECT_EQ(flags.GetString("map"), "a=b c");
}

TEST(Flags, BareBooleanTurnsOnAndExplicitFalseTurnsOff) {
  Flags flags = KeyframesFlags();
  ASSERT_TRUE(flags.Parse({"--json"}).ok());
  EXPECT_TRUE(flags.GetBool("json"));

  Flags off = KeyframesFlags();
  ASSERT_TRUE(off.Parse({"--json=true", "--json=false"}).ok());
  EXPECT_FALSE(off.GetBool("json"));
}

TEST(Flags, BooleanDoesNotSwallowTheNextArgument) {
  Flags flags = KeyframesFlags();
  ASSERT_TRUE(flags.Parse({"--json", "lab"}).ok());
  EXPECT_TRUE(flags.GetBool("json"));
  EXPECT_EQ(flags.positional(), std::vector<std::string>{"lab"});
}

TEST(Flags, ShortHelpIsTheHelpFlag) {
  Flags flags = KeyframesFlags();
  ASSERT_TRUE(flags.Parse({"-h"}).ok());
  EXPECT_TRUE(flags.GetBool("help"));
}

TEST(Flags, PositionalArgumentsKeepTheirOrderAroundFlags) {
  Flags flags = KeyframesFlags();
  ASSERT_TRUE(flags.Parse({"first", "--domain", "3", "second", "--", "--json", "-"}).ok());
  EXPECT_EQ(flags.positional(), (std::vector<std::string>{"first", "second", "--json", "-"}));
  EXPECT_FALSE(flags.GetBool("json"));
}

TEST(Flags, LastOccurrenceWins) {
  Flags flags = KeyframesFlags();
  ASSERT_TRUE(flags.Parse({"--tail", "3", "--tail", "9"}).ok());
  EXPECT_EQ(flags.GetInt("tail"), 9);
}

TEST(Flags, UnknownFlagIsNamedInTheError) {
  Flags flags = KeyframesFlags();
  const Status status = flags.Parse({"--domain", "1", "--robto", "r1"});
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(status.message().find("--robto"), std::string::npos) << status.message();
}

TEST(Flags, UnknownFlagWithValueIsNamedWithoutTheValue) {
  Flags flags = KeyframesFlags();
  const Status status = flags.Parse({"--colour=red"});
  EXPECT_EQ(status.message(), "unknown flag --colour");
}

TEST(Flags, SingleDashFlagIsRejected) {
  Flags flags = KeyframesFlags();
  const Status status = flags.Parse({"-j"});
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(status.message().find("-j"), std::string::npos);
}

TEST(Flags, MissingValueAtTheEndIsAnError) {
  Flags flags = KeyframesFlags();
  const Status status = flags.Parse({"--map"});
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(status.message().find("--map needs a value"), std::string::npos) << status.message();
}

TEST(Flags, FlagInPlaceOfAValueIsAMissingValue) {
  Flags flags = KeyframesFlags();
  const Status status = flags.Parse({"--map", "--json"});
  EXPECT_NE(status.message().find("--map needs a value"), std::string::npos) << status.message();
}

TEST(Flags, NonIntegerIsRejected) {
  for (const char* bad : {"abc", "3x", "", "1.5", " 4"}) {
    Flags flags = KeyframesFlags();
    const Status status = flags.Parse({std::string("--domain=") + bad});
    EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument) << bad;
    EXPECT_NE(status.message().find("--domain expects an integer"), std::string::npos)
        << status.message();
  }
}

TEST(Flags, IntegerOutOfRangeNamesTheRange) {
  Flags flags = KeyframesFlags();
  const Status status = flags.Parse({"--tail", "0"});
  EXPECT_EQ(status.message(), "flag --tail must be between 1 and 100000, got 0");

  Flags negative = KeyframesFlags();
  EXPECT_FALSE(negative.Parse({"--domain", "-1"}).ok());
  Flags huge = KeyframesFlags();
  EXPECT_NE(huge.Parse({"--domain", "99999999999999999999"}).message().find("between 0 and 232"),
            std::string::npos);
}

TEST(Flags, ChoiceOutsideTheListNamesTheChoices) {
  Flags flags = KeyframesFlags();
  const Status status = flags.Parse({"--dds", "opendds"});
  EXPECT_EQ(status.message(), "flag --dds must be one of fastdds, cyclonedds, got 'opendds'");
  EXPECT_EQ(flags.GetString("dds"), "fastdds");
}

TEST(Flags, BooleanWithAWordThatIsNotTrueOrFalseIsRejected) {
  Flags flags = KeyframesFlags();
  EXPECT_EQ(flags.Parse({"--json=yes"}).code(), ErrorCode::kInvalidArgument);
}

TEST(Flags, DescribeListsEveryFlagAlignedWithItsDefault) {
  Flags flags;
  flags.DefineInt("domain", 0, 0, 232, "N", "DDS domain id");
  flags.DefineBool("json", "print JSON");
  EXPECT_EQ(flags.Describe(),
            "  --domain N  DDS domain id (default 0)\n"
            "  --json      print JSON\n");
}

}  // namespace
}  // namespace placegraph::options
