// `placegraph export` and `placegraph import` against a real placegraphd mapping two simulated
// robots (placegraph-sim) through a generated building: the snapshot round trip (export -> import
// -> export gives the same bytes, and both maps answer the same), the imported map surviving a
// restart unremapped, the Nav2 GeoJSON, DOT and PNG exports, and the refused imports.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "client/process/child_process.h"
#include "tests/testing/daemon_process.h"

namespace placegraph::testing {
namespace {

namespace fs = std::filesystem;

constexpr char kMap[] = "building";
constexpr char kCopy[] = "building-copy";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A listing of `map` with the map's name taken out, to compare with another map's.
std::string Listing(DaemonProcess& daemon, std::vector<std::string> args, const std::string& map) {
  args.insert(args.end(), {"--map", map, "--json"});
  const process::RunResult r = daemon.Cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  return std::regex_replace(r.out, std::regex("\"" + map + "\""), "\"MAP\"");
}

// One daemon for the suite: mapping the run takes most of its time.
class MapExport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(process::MakeTempDir("placegraph-map-export"));
    daemon_ = new DaemonProcess(dir_->string(), process::TestDomain());
    ASSERT_TRUE(daemon_->Start());
    ASSERT_EQ(daemon_->Cli({"map", "create", kMap}).exit_code, 0);
    const process::RunResult sim =
        process::Run({process::BinaryPath("client/sim/placegraph-sim"), "--robots", "2", "--seed", "2", "--map", kMap,
                      "--domain", std::to_string(daemon_->domain())},
                     (*dir_ / "sim").string(), std::chrono::seconds(120));
    ASSERT_EQ(sim.exit_code, 0) << sim.out << sim.err;
    // The segmenter runs after the commit: wait until the map stops changing.
    std::string last;
    for (int stable = 0, i = 0; stable < 3 && i < 150; ++i) {
      const std::string now = daemon_->Cli({"places", "--map", kMap, "--all", "--json"}).out +
                              daemon_->Cli({"junctions", "--map", kMap, "--json"}).out;
      stable = (now == last) ? stable + 1 : 0;
      last = now;
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
    }
    ready_ = true;
  }
  static void TearDownTestSuite() {
    const bool failed = ::testing::UnitTest::GetInstance()->failed_test_count() > 0;
    if (daemon_) {
      EXPECT_EQ(daemon_->Stop(), 0) << daemon_->Log();
    }
    delete daemon_;
    daemon_ = nullptr;
    if (!failed) process::RemoveTree(dir_->string());
    delete dir_;
  }
  void SetUp() override {
    if (!ready_) GTEST_SKIP() << "the suite's set-up failed (reported above)";
  }
  static std::string Path(const std::string& name) { return (*dir_ / name).string(); }
  static process::RunResult Export(const std::string& map, const std::string& format, const std::string& out) {
    return daemon_->Cli({"export", "--map", map, "--format", format, "--out", out});
  }

  static fs::path* dir_;
  static DaemonProcess* daemon_;
  static bool ready_;
};

fs::path* MapExport::dir_ = nullptr;
DaemonProcess* MapExport::daemon_ = nullptr;
bool MapExport::ready_ = false;

TEST_F(MapExport, SnapshotRoundTripGivesTheSameBytesAndTheSameAnswers) {
  // A blocked edge and a restriction travel with the map.
  auto places = daemon_->CliJson({"places", "--map", kMap});
  ASSERT_TRUE(places);
  auto route = daemon_->CliJson({"route", "--map", kMap, "--from",
                                 std::to_string(static_cast<uint64_t>((*places)["places"][0]["place_id"].number())), "--to",
                                 std::to_string(static_cast<uint64_t>((*places)["places"].array().back()["place_id"].number())),
                                 "--json"});
  ASSERT_TRUE(route);
  const auto& steps = (*route)["steps"].array();
  ASSERT_GE(steps.size(), 2u);
  const std::string edge = std::to_string(static_cast<uint64_t>(steps[1]["edge_id"].number()));
  ASSERT_EQ(daemon_->Cli({"edge", "block", edge, "--map", kMap, "--reason", "wet floor"}).exit_code, 0);
  ASSERT_EQ(daemon_->Cli({"edge", "restrict", edge, "--map", kMap, "--robot", "tall-bot", "--reason", "low door"}).exit_code, 0);
  ASSERT_EQ(Export(kMap, "snapshot", Path("a.snapshot")).exit_code, 0);
  auto imported = daemon_->CliJson({"import", "--snapshot", Path("a.snapshot"), "--map", kCopy});
  ASSERT_TRUE(imported);
  EXPECT_GT((*imported)["places"].number(), 0) << "the run made no places";
  EXPECT_GT((*imported)["junctions"].number(), 0) << "the run made no junctions";
  std::printf("snapshot: %.0f bytes, %.0f places, %.0f junctions, %.0f keyframes\n", (*imported)["bytes"].number(),
              (*imported)["places"].number(), (*imported)["junctions"].number(), (*imported)["keyframes"].number());
  const process::RunResult again = Export(kCopy, "snapshot", Path("b.snapshot"));
  ASSERT_EQ(again.exit_code, 0) << again.out << again.err;
  const std::string a = ReadFile(Path("a.snapshot")), b = ReadFile(Path("b.snapshot"));
  EXPECT_GT(a.size(), 100u);
  EXPECT_TRUE(a == b) << "export -> import -> export: " << a.size() << " bytes, then " << b.size();
  // The queries a user asks answer the same on both maps.
  EXPECT_EQ(Listing(*daemon_, {"places", "--all"}, kCopy), Listing(*daemon_, {"places", "--all"}, kMap));
  EXPECT_EQ(Listing(*daemon_, {"junctions"}, kCopy), Listing(*daemon_, {"junctions"}, kMap));
  const std::string edges = Listing(*daemon_, {"edge", "list"}, kCopy);
  EXPECT_EQ(edges, Listing(*daemon_, {"edge", "list"}, kMap));
  EXPECT_NE(edges.find("\"blocked\":true"), std::string::npos) << edges;
  EXPECT_NE(edges.find("tall-bot"), std::string::npos) << edges;
  const std::string first = std::to_string(static_cast<uint64_t>((*places)["places"][0]["place_id"].number()));
  EXPECT_EQ(Listing(*daemon_, {"place", first}, kCopy), Listing(*daemon_, {"place", first}, kMap));

  // A restart rebuilds the mapped map from its log; the imported one stays as imported.
  ASSERT_EQ(daemon_->Stop(), 0) << daemon_->Log();
  ASSERT_TRUE(daemon_->Start());
  ASSERT_EQ(Export(kCopy, "snapshot", Path("c.snapshot")).exit_code, 0);
  EXPECT_TRUE(ReadFile(Path("c.snapshot")) == a) << "the imported map changed across a restart";
}

TEST_F(MapExport, ImportRefusesAnExistingMapAndAFileThatIsNoSnapshot) {
  ASSERT_EQ(Export(kMap, "snapshot", Path("d.snapshot")).exit_code, 0);
  const std::string maps_before = daemon_->Cli({"maps", "--json"}).out;
  const process::RunResult onto = daemon_->Cli({"import", "--snapshot", Path("d.snapshot"), "--map", kMap});
  EXPECT_NE(onto.exit_code, 0);
  EXPECT_NE(onto.err.find("already exists"), std::string::npos) << onto.err;
  std::ofstream(Path("junk.snapshot")) << "not a snapshot at all";
  const process::RunResult junk = daemon_->Cli({"import", "--snapshot", Path("junk.snapshot"), "--map", "junk"});
  EXPECT_NE(junk.exit_code, 0);
  EXPECT_NE(junk.err.find("snapshot"), std::string::npos) << junk.err;
  EXPECT_EQ(daemon_->Cli({"maps", "--json"}).out, maps_before) << "a refused import changed the maps";
}

TEST_F(MapExport, GeoJsonHoldsANodePerPlaceAndJunctionAndTwoFeaturesPerEdge) {
  ASSERT_EQ(Export(kMap, "geojson", Path("map.geojson")).exit_code, 0);
  auto doc = JsonValue::Parse(ReadFile(Path("map.geojson")));
  ASSERT_TRUE(doc);
  EXPECT_EQ((*doc)["type"].string(), "FeatureCollection");
  auto places = daemon_->CliJson({"places", "--map", kMap});
  auto junctions = daemon_->CliJson({"junctions", "--map", kMap});
  ASSERT_TRUE(places && junctions);
  size_t nodes = 0, edges = 0;
  for (const JsonValue& f : (*doc)["features"].array()) {
    (f["geometry"]["type"].string() == "Point" ? nodes : edges) += 1;
  }
  EXPECT_EQ(nodes, (*places)["places"].size() + (*junctions)["junctions"].size());
  EXPECT_GT(edges, 0u);
  EXPECT_EQ(edges % 2, 0u);
}

TEST_F(MapExport, DotAndPngAreWritten) {
  ASSERT_EQ(Export(kMap, "dot", Path("map.dot")).exit_code, 0);
  EXPECT_EQ(ReadFile(Path("map.dot")).rfind("graph \"placegraph map building\" {", 0), 0u);
  const process::RunResult png = Export(kMap, "png", Path("map.png"));
  ASSERT_EQ(png.exit_code, 0) << png.out << png.err;
  const cv::Mat image = cv::imread(Path("map.png"));
  EXPECT_FALSE(image.empty());
  const process::RunResult bad = Export(kMap, "svg", Path("map.svg"));
  EXPECT_EQ(bad.exit_code, 2) << "a usage error";
}

}  // namespace
}  // namespace placegraph::testing
