#include "service/options/option_table.h"

#include <gtest/gtest.h>

namespace placegraph::options {
namespace {

enum class Colour { kRed, kBlue };
constexpr EnumNames<Colour, 2> kColours = {{{Colour::kRed, "red"}, {Colour::kBlue, "blue"}}};

struct Inner {
  double ratio = 0.4;
  Status Validate() const { return ratio <= 1.0 ? Status::Ok() : InvalidArgument("ratio must be <= 1"); }
};

struct Outer {
  int count = 3;
  bool enabled = true;
  std::string name = "lab";
  std::chrono::milliseconds delay{20};
  Colour colour = Colour::kBlue;
  Inner inner;
};

const OptionTable<Outer>& Table() {
  static const OptionTable<Outer> table = [] {
    OptionTable<Outer> t = {
        Field("count", &Outer::count, "how many"),
        Field("enabled", &Outer::enabled, "on or off"),
        Value<Outer>("the-name", "name", [](Outer& o) -> auto& { return o.name; }, "a name"),
        Field("delay", &Outer::delay, "milliseconds"),
        ChoiceField("colour", &Outer::colour, EnumChoices(kColours),
                    [](std::string_view n) { return ParseEnum(kColours, n); }, "paint"),
    };
    AddPart(t, "inner", &Outer::inner, OptionTable<Inner>{Field("ratio", &Inner::ratio, "a ratio")});
    return t;
  }();
  return table;
}

TEST(OptionTable, DescribesEveryOptionWithItsValue) {
  EXPECT_EQ(FormatConfig(DescribeOptions(Table(), Outer{})),
            "count = 3  # how many\n"
            "enabled = true  # on or off\n"
            "the-name = lab  # a name\n"
            "delay = 20  # milliseconds\n"
            "colour = blue  # paint\n"
            "inner.ratio = 0.4  # a ratio\n");
}

TEST(OptionTable, PrintedValuesParseBackToTheSameValues) {
  Outer changed;
  changed.count = -7;
  changed.enabled = false;
  changed.name = "a b";
  changed.delay = std::chrono::milliseconds(0);
  changed.colour = Colour::kRed;
  changed.inner.ratio = 0.1 + 0.2;  // not a short decimal
  Outer parsed;
  for (const OptionLine& line : DescribeOptions(Table(), changed)) {
    ASSERT_TRUE(SetOption(Table(), parsed, line.key, line.value, "test").ok()) << line.key;
  }
  EXPECT_EQ(parsed.count, -7);
  EXPECT_FALSE(parsed.enabled);
  EXPECT_EQ(parsed.name, "a b");
  EXPECT_EQ(parsed.delay.count(), 0);
  EXPECT_EQ(parsed.colour, Colour::kRed);
  EXPECT_EQ(parsed.inner.ratio, 0.1 + 0.2);
}

TEST(SetOption, UnknownKeyIsNamedWithWhereItCameFrom) {
  Outer o;
  EXPECT_EQ(SetOption(Table(), o, "inner.ratoi", "1", "a.conf:4").message(), "a.conf:4: unknown key 'inner.ratoi'");
}

TEST(SetOption, BadValueNamesTheKeyAndTheValue) {
  Outer o;
  EXPECT_EQ(SetOption(Table(), o, "count", "3x", "a.conf:2").message(), "a.conf:2: count expects an integer, got '3x'");
  EXPECT_EQ(SetOption(Table(), o, "inner.ratio", "half", "f:1").message(), "f:1: inner.ratio expects a number, got 'half'");
  EXPECT_EQ(SetOption(Table(), o, "enabled", "yes", "f:1").message(), "f:1: enabled expects true or false, got 'yes'");
  EXPECT_EQ(SetOption(Table(), o, "colour", "green", "f:1").message(), "f:1: colour must be one of red, blue, got 'green'");
  EXPECT_EQ(SetOption(Table(), o, "count", "99999999999", "f:1").message(),
            "f:1: count expects an integer of at most 2147483647, got 99999999999");
  EXPECT_EQ(o.count, 3) << "a refused value changes nothing";
}

TEST(Flags, TakeTheirDefaultsFromTheStructAndApplyOnlyWhatWasGiven) {
  Flags flags;
  DefineFlags(Table(), Outer{}, flags);
  EXPECT_NE(flags.Describe().find("--count N"), std::string::npos);
  EXPECT_NE(flags.Describe().find("how many (default 3)"), std::string::npos) << flags.Describe();
  ASSERT_TRUE(flags.Parse({"--inner.ratio", "0.9", "--enabled=false", "--colour=red"}).ok());
  Outer o;
  o.count = 11;  // set elsewhere (a config file): a flag not given leaves it
  ASSERT_TRUE(ApplyFlags(Table(), flags, o).ok());
  EXPECT_EQ(o.count, 11);
  EXPECT_EQ(o.inner.ratio, 0.9);
  EXPECT_FALSE(o.enabled);
  EXPECT_EQ(o.colour, Colour::kRed);
}

TEST(Flags, TypeErrorsNameTheFlag) {
  Flags flags;
  DefineFlags(Table(), Outer{}, flags);
  ASSERT_TRUE(flags.Parse({"--delay", "soon"}).ok()) << "the flag parser takes text; the table types it";
  Outer o;
  EXPECT_EQ(ApplyFlags(Table(), flags, o).message(), "flag --delay expects an integer, got 'soon'");
}

TEST(NamingKeys, AMemberPathBecomesItsKey) {
  EXPECT_EQ(NamingKeys(Table(), InvalidArgument("name must not be empty")).message(), "the-name must not be empty");
  EXPECT_EQ(NamingKeys(Table(), InvalidArgument("inner.ratio must be <= 1")).message(), "inner.ratio must be <= 1");
  EXPECT_EQ(NamingKeys(Table(), InvalidArgument("something else")).message(), "something else");
}

}  // namespace
}  // namespace placegraph::options
