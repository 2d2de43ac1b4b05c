// ParseDaemonArguments end to end (flags, config files, validation, --print-config), and the
// copies of the option list a person reads: deploy/placegraphd.conf and README's Configuration.
#include "service/daemon/daemon_options.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "service/options/config_file.h"

namespace placegraph::daemon {
namespace {

// A config file under the test's temporary folder, removed when the test ends.
class ConfigFile {
 public:
  explicit ConfigFile(const std::string& text)
      : path_(::testing::TempDir() + "/placegraphd-" + std::to_string(::getpid()) + "-" +
              std::to_string(next_++) + ".conf") {
    std::ofstream(path_) << text;
  }
  ~ConfigFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  static inline int next_ = 0;
  std::string path_;
};

std::string ReadSourceFile(const std::string& relative) {
  std::ifstream in(std::string(PLACEGRAPH_SOURCE_DIR) + "/" + relative);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Message(const std::vector<std::string>& args) {
  auto parsed = ParseDaemonArguments(args);
  EXPECT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.status().code(), ErrorCode::kInvalidArgument);
  return parsed.status().message();
}

TEST(ParseDaemonArguments, OnlyTheDatabaseGivesTheStructsDefaults) {
  auto o = ParseDaemonArguments({"--db", "/tmp/m.db"});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_EQ(o->store.path, "/tmp/m.db");
  DaemonOptions defaults;
  defaults.store.path = "/tmp/m.db";
  EXPECT_EQ(DescribeDaemonOptions(*o), DescribeDaemonOptions(defaults));
  EXPECT_EQ(o->transport.participant_name, "placegraphd");
  EXPECT_FALSE(o->help);
  EXPECT_FALSE(o->print_config);
}

TEST(ParseDaemonArguments, FlagsSetEveryDaemonOption) {
  auto o = ParseDaemonArguments({"--db=/tmp/m.db", "--domain", "7", "--dds", "cyclonedds", "--auto-create-maps",
                                 "--log-level", "debug", "--loopback-only", "--max-batch-samples", "50",
                                 "--max-batch-delay-ms", "0", "--class-count", "20", "--no-mapping", "--ablate",
                                 "covisibility"});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_EQ(o->transport.domain_id, 7);
  EXPECT_EQ(o->vendor, transport::Vendor::kCycloneDds);
  EXPECT_TRUE(o->ingest.auto_create_maps);
  EXPECT_EQ(o->log_level, LogLevel::kDebug);
  EXPECT_TRUE(o->transport.require_loopback);
  EXPECT_EQ(o->store.max_batch_samples, 50u);
  EXPECT_EQ(o->store.max_batch_delay.count(), 0) << "0: commit without waiting";
  EXPECT_EQ(o->ingest.validation.class_count, 20u);
  EXPECT_FALSE(o->mapping);
  EXPECT_EQ(o->segmenter.ablation, mapping::st360::Ablation::kNoCovisibility);
}

TEST(ParseDaemonArguments, ConfigFileSetsOptionsAndFlagsWin) {
  ConfigFile conf("# comment\ndb = /tmp/from-file.db\ndomain = 3\nmax-batch-delay-ms = 5  # short\n"
                  "auto-create-maps = true\nsegmenter.st360.change.change_threshold = 0.3\n");
  auto o = ParseDaemonArguments({"--config", conf.path(), "--domain", "4", "--auto-create-maps=false"});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_EQ(o->store.path, "/tmp/from-file.db");
  EXPECT_EQ(o->transport.domain_id, 4) << "the flag wins";
  EXPECT_FALSE(o->ingest.auto_create_maps) << "the flag wins";
  EXPECT_EQ(o->store.max_batch_delay.count(), 5);
  EXPECT_EQ(o->segmenter.st360.change.change_threshold, 0.3);
}

TEST(ParseDaemonArguments, FlagsWinWhereverTheyStand) {
  ConfigFile conf("db = /tmp/a.db\nclass-count = 10\n");
  auto o = ParseDaemonArguments({"--class-count", "12", "--config", conf.path()});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_EQ(o->ingest.validation.class_count, 12u);
}

TEST(ParseDaemonArguments, SegmenterKeysComeFromFlagsToo) {
  auto o = ParseDaemonArguments({"--db", "/tmp/m.db", "--segmenter.st360.global_merge.enabled=false",
                                 "--segmenter.st360.change.object_role", "weighted",
                                 "--segmenter.st360.doorway.max_width_m", "1.1"});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_FALSE(o->segmenter.st360.global_merge.enabled);
  EXPECT_EQ(o->segmenter.st360.change.object_role, mapping::st360::ChangeOptions::ObjectRole::kWeighted);
  EXPECT_EQ(o->segmenter.st360.doorway.max_width_m, 1.1);
}

TEST(ParseDaemonArguments, EverySegmenterMemberIsAKey) {
  // Each key set to its printed default parses: the table reaches every member it lists.
  DaemonOptions defaults;
  std::string text = "db = /tmp/m.db\n";
  size_t segmenter_keys = 0;
  for (const options::OptionLine& line : DescribeDaemonOptions(defaults)) {
    if (line.key.rfind("segmenter.", 0) != 0) continue;
    ++segmenter_keys;
    text += line.key + " = " + line.value + "\n";
  }
  EXPECT_GT(segmenter_keys, 70u);
  ConfigFile conf(text);
  auto o = ParseDaemonArguments({"--config", conf.path()});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_EQ(o->segmenter, defaults.segmenter);
}

TEST(ParseDaemonArguments, UnknownKeyNamesFileLineAndKey) {
  ConfigFile conf("db = /tmp/m.db\n\nsegmenter.st360.change.threshold = 0.4\n");
  EXPECT_EQ(Message({"--config", conf.path()}), conf.path() + ":3: unknown key 'segmenter.st360.change.threshold'");
}

TEST(ParseDaemonArguments, BadValueNamesFileLineAndKey) {
  ConfigFile conf("db = /tmp/m.db\nmax-batch-delay-ms = soon\n");
  EXPECT_EQ(Message({"--config", conf.path()}),
            conf.path() + ":2: max-batch-delay-ms expects an integer, got 'soon'");
  ConfigFile choice("dds = opendds\n");
  EXPECT_EQ(Message({"--config", choice.path()}),
            choice.path() + ":1: dds must be one of fastdds, cyclonedds, got 'opendds'");
  ConfigFile real("segmenter.st360.change.th = half\n");
  EXPECT_EQ(Message({"--config", real.path()}), real.path() + ":1: segmenter.st360.change.th expects a number, got 'half'");
}

TEST(ParseDaemonArguments, AConfigFileCannotNameAnother) {
  ConfigFile conf("db = /tmp/m.db\nconfig = /etc/other.conf\n");
  EXPECT_EQ(Message({"--config", conf.path()}), conf.path() + ":2: a config file cannot name another");
}

TEST(ParseDaemonArguments, AMissingConfigFileIsNamed) {
  EXPECT_NE(Message({"--db", "/tmp/m.db", "--config", "/nonexistent.conf"}).find("/nonexistent.conf"),
            std::string::npos);
}

TEST(ParseDaemonArguments, BadFlagsAreNamed) {
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "--domian", "3"}), "unknown flag --domian");
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "--domain", "x"}), "flag --domain expects an integer, got 'x'");
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "--max-batch-samples", "-1"}),
            "flag --max-batch-samples expects a non-negative integer, got '-1'");
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "--ablate", "doors"}),
            "flag --ablate must be one of none, objects, covisibility, merge, got 'doors'");
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "extra"}), "unexpected argument 'extra'");
}

TEST(ParseDaemonArguments, EachRuleIsCheckedOnceAndNamesItsKey) {
  EXPECT_EQ(Message({}), "db must name a file");
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "--max-batch-delay-ms", "-1"}),
            "max-batch-delay-ms must be between 0 and 60000 ms, got -1");
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "--max-batch-samples", "0"}), "max-batch-samples must be at least 1");
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "--domain", "233"}), "domain must be in [0, 232]");
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "--class-count", "0"}), "class-count must be in [1, 65535]");
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "--segmenter.st360.change.th", "1"}),
            "segmenter.st360.change.th must be in (0, 1)");
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "--segmenter.st360.doorway.open_from_m", "2"}),
            "segmenter.st360.doorway.open_from_m must be > 0 and <= open_to_m");
  EXPECT_EQ(Message({"--db", "/tmp/m.db", "--segmenter.st360.change.use_objects=false",
                     "--segmenter.st360.change.use_covisibility=false"}),
            "segmenter.st360.change.use_covisibility and use_objects must not both be false");
}

TEST(ParseDaemonArguments, HelpNeedsNothingElse) {
  auto o = ParseDaemonArguments({"-h"});
  ASSERT_TRUE(o.ok());
  EXPECT_TRUE(o->help);
  EXPECT_NE(DaemonUsage().find("--max-batch-delay-ms MS"), std::string::npos) << DaemonUsage();
  EXPECT_NE(DaemonUsage().find("(default 20)"), std::string::npos) << DaemonUsage();
}

TEST(ParseDaemonArguments, PrintedConfigParsesBackToTheSameOptions) {
  auto o = ParseDaemonArguments({"--db", "/tmp/round trip.db", "--domain", "9", "--dds", "cyclonedds",
                                 "--no-mapping", "--ablate", "merge", "--max-batch-delay-ms", "0",
                                 "--segmenter.st360.change.min_confidence", "0.35",
                                 "--segmenter.st360.global_merge.affinity_threshold", "0.123456789",
                                 "--segmenter.st360.change.both_empty", "zero", "--print-config"});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_TRUE(o->print_config);
  const std::string printed = options::FormatConfig(DescribeDaemonOptions(*o));
  ConfigFile conf(printed);
  auto back = ParseDaemonArguments({"--config", conf.path()});
  ASSERT_TRUE(back.ok()) << back.status().message() << "\n" << printed;
  EXPECT_EQ(options::FormatConfig(DescribeDaemonOptions(*back)), printed);
  EXPECT_EQ(back->segmenter, o->segmenter);
  EXPECT_EQ(back->store.path, "/tmp/round trip.db");
  EXPECT_EQ(back->store.max_batch_delay, o->store.max_batch_delay);
  EXPECT_EQ(back->transport.domain_id, 9);
  EXPECT_EQ(back->vendor, transport::Vendor::kCycloneDds);
  EXPECT_FALSE(back->mapping);
  EXPECT_FALSE(back->print_config);
}

TEST(DescribeDaemonOptions, EveryLineHasAKeyAValueAndAComment) {
  std::set<std::string> keys;
  for (const options::OptionLine& line : DescribeDaemonOptions(DaemonOptions{})) {
    EXPECT_TRUE(keys.insert(line.key).second) << "twice: " << line.key;
    EXPECT_FALSE(line.comment.empty()) << line.key;
    EXPECT_EQ(line.comment.find('#'), std::string::npos) << line.key;
  }
}

// deploy/placegraphd.conf lists every option: the daemon's keys set, the segmenter's commented out
// ("# key = value  # comment"), each with the default DaemonOptions holds (db, which has none,
// names the packaged path).
TEST(DeployedConfig, ListsEveryOptionWithItsDefault) {
  const std::string text = ReadSourceFile("deploy/placegraphd.conf");
  ASSERT_FALSE(text.empty());
  const std::regex line_pattern(R"(^(#\s*)?([a-z][a-z0-9_.-]*)\s*=\s*(.*?)\s*(#.*)?$)");
  std::map<std::string, std::pair<std::string, bool>> listed;  // key -> value, commented out
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, line_pattern)) continue;
    EXPECT_TRUE(listed.emplace(m[2], std::make_pair(m[3].str(), m[1].matched)).second) << "listed twice: " << m[2];
  }
  std::set<std::string> known;
  for (const options::OptionLine& option : DescribeDaemonOptions(DaemonOptions{})) {
    known.insert(option.key);
    const auto it = listed.find(option.key);
    if (it == listed.end()) {
      ADD_FAILURE() << "deploy/placegraphd.conf lacks " << option.key << " = " << option.value;
      continue;
    }
    if (option.key == "db") {
      EXPECT_FALSE(it->second.first.empty()) << "db names the packaged database";
    } else {
      EXPECT_EQ(it->second.first, option.value) << "deploy/placegraphd.conf: another default for " << option.key;
    }
    const bool part_key = option.key.rfind("segmenter.", 0) == 0 || option.key.rfind("junctions.", 0) == 0 ||
                          option.key.rfind("localize.", 0) == 0;
    EXPECT_EQ(it->second.second, part_key)
        << option.key << ": daemon keys are set, segmenter, junctions and localize keys commented out";
  }
  for (const auto& [key, value] : listed) {
    EXPECT_TRUE(known.count(key)) << "deploy/placegraphd.conf names an option placegraphd lacks: " << key;
  }
  // And placegraphd reads it.
  auto o = ParseDaemonArguments({"--config", std::string(PLACEGRAPH_SOURCE_DIR) + "/deploy/placegraphd.conf"});
  EXPECT_TRUE(o.ok()) << o.status().message();
}

// README's Configuration table has a row "| `--KEY` / `KEY` | DEFAULT | ... |" for every flag of
// the daemon with the default DaemonOptions holds ("(required)" for db), and no other rows.
TEST(ReadmeConfiguration, ListsEveryDaemonFlagWithItsDefault) {
  const std::string text = ReadSourceFile("README.md");
  const std::regex row_pattern(R"(^\| `--([a-z-]+)` / `([a-z-]+)` \| ([^|]*?) \|)");
  std::map<std::string, std::string> rows;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row_pattern)) continue;
    EXPECT_EQ(m[1], m[2]) << "README: the flag and the key differ: " << line;
    rows[m[1]] = m[3];
  }
  std::set<std::string> known;
  for (const options::OptionLine& option : DescribeDaemonOptions(DaemonOptions{})) {
    // README points to --print-config for the segmenter's and the junction layer's keys.
    if (option.key.rfind("segmenter.", 0) == 0 || option.key.rfind("junctions.", 0) == 0 ||
        option.key.rfind("localize.", 0) == 0) {
      continue;
    }
    known.insert(option.key);
    const auto it = rows.find(option.key);
    if (it == rows.end()) {
      ADD_FAILURE() << "README's Configuration table lacks --" << option.key;
      continue;
    }
    EXPECT_EQ(it->second, option.key == "db" ? "(required)" : option.value) << "README: default of --" << option.key;
  }
  for (const auto& [key, value] : rows) {
    EXPECT_TRUE(known.count(key)) << "README's Configuration table names a flag placegraphd lacks: --" << key;
  }
}

}  // namespace
}  // namespace placegraph::daemon
