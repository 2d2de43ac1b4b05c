// `placegraph places`, `placegraph place ID` and `placegraph render` against a real placegraphd
// mapping two simulated robots (placegraph-sim) through a small two-room floor plan.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "client/process/child_process.h"
#include "client/render/render_test_data.h"
#include "tests/testing/daemon_process.h"

namespace placegraph::testing {
namespace {

namespace fs = std::filesystem;

constexpr char kMap[] = "two-rooms";

// 8 m x 4 m at 0.05 m/px, a wall at x = 4 m with a 1 m door; the ground truth closes the door.
void WriteTwoRoomPlan(const fs::path& dir) {
  cv::Mat plan(80, 160, CV_8UC1, cv::Scalar(255));
  cv::rectangle(plan, cv::Rect(0, 0, 160, 80), cv::Scalar(0), 2);
  cv::rectangle(plan, cv::Rect(79, 0, 2, 30), cv::Scalar(0), cv::FILLED);
  cv::rectangle(plan, cv::Rect(79, 50, 2, 30), cv::Scalar(0), cv::FILLED);
  cv::Mat gt = plan.clone();
  cv::rectangle(gt, cv::Rect(79, 30, 2, 20), cv::Scalar(0), cv::FILLED);
  cv::imwrite((dir / "two_rooms.png").string(), plan);
  cv::imwrite((dir / "two_rooms_gt_segmentation.png").string(), gt);
}

// One keyframe as `placegraph keyframes --json` lists it.
struct ListedKeyframe {
  std::string robot;
  double place = 0;
  double x = 0, y = 0;
};

std::set<std::string> Strings(const JsonValue& array) {
  std::set<std::string> out;
  for (const JsonValue& v : array.array()) out.insert(v.string());
  return out;
}

// One daemon for the whole suite: mapping the run takes most of its time.
class CliPlaces : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(process::MakeTempDir("placegraph-cli-places"));
    WriteTwoRoomPlan(*dir_);
    daemon_ = new DaemonProcess(dir_->string(), process::TestDomain());
    ASSERT_TRUE(daemon_->Start());
    ASSERT_EQ(daemon_->Cli({"map", "create", kMap}).exit_code, 0);
    const process::RunResult sim = placegraph::process::Run({process::BinaryPath("client/sim/placegraph-sim"), "--world", (*dir_ / "two_rooms.png").string(),
                               "--robots", "2", "--seed", "3", "--map", kMap, "--domain",
                               std::to_string(daemon_->domain())},
                              (*dir_ / "sim").string(), std::chrono::seconds(60));
    ASSERT_EQ(sim.exit_code, 0) << sim.out << sim.err;
    // The segmenter runs after the commit: wait until the place list stops changing.
    std::string last;
    for (int stable = 0, i = 0; stable < 3 && i < 100; ++i) {
      const std::string now = daemon_->Cli({"places", "--map", kMap, "--all", "--json"}).out;
      stable = (now == last) ? stable + 1 : 0;
      last = now;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    auto places = daemon_->CliJson({"places", "--map", kMap});
    ASSERT_TRUE(places);
    places_ = new JsonValue((*places)["places"]);
    ASSERT_GE(places_->size(), 1u) << "the daemon made no places";
    keyframes_ = new std::vector<ListedKeyframe>;
    for (const std::string robot : {"robot-1", "robot-2"}) {
      auto listed = daemon_->CliJson({"keyframes", "--map", kMap, "--robot", robot, "--tail", "4096"});
      ASSERT_TRUE(listed);
      for (const JsonValue& k : (*listed)["keyframes"].array()) {
        keyframes_->push_back({robot, k["place_id"].number(), k["x"].number(), k["y"].number()});
      }
    }
    ASSERT_GT(keyframes_->size(), 20u);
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
    delete places_;
    delete keyframes_;
  }
  void SetUp() override {
    if (!ready_) GTEST_SKIP() << "the suite's set-up failed (reported above)";
  }

  // A file in the suite's folder.
  static std::string Path(const std::string& name) { return (*dir_ / name).string(); }

  static fs::path* dir_;
  static DaemonProcess* daemon_;
  static JsonValue* places_;                    // `places --json`: the live places
  static std::vector<ListedKeyframe>* keyframes_;  // `keyframes --json` of both robots
  static bool ready_;                           // the set-up ran to its end
};

fs::path* CliPlaces::dir_ = nullptr;
DaemonProcess* CliPlaces::daemon_ = nullptr;
JsonValue* CliPlaces::places_ = nullptr;
std::vector<ListedKeyframe>* CliPlaces::keyframes_ = nullptr;
bool CliPlaces::ready_ = false;

TEST_F(CliPlaces, PlacesListEachLivePlaceOnceWithTheRobotsAndKeyframesThatMadeIt) {
  std::map<double, std::set<std::string>> robots_of;
  std::map<double, int> keyframes_of;
  for (const ListedKeyframe& k : *keyframes_) {
    robots_of[k.place].insert(k.robot);
    ++keyframes_of[k.place];
  }
  std::set<double> ids;
  for (const JsonValue& p : places_->array()) {
    const double id = p["place_id"].number();
    EXPECT_TRUE(ids.insert(id).second) << "place " << id << " listed twice";
    EXPECT_EQ(p["merged_into"].number(), 0) << "a merged place without --all";
    EXPECT_EQ(p["keyframes"].number(), keyframes_of[id]) << "place " << id;
    EXPECT_EQ(Strings(p["robots"]), robots_of[id]) << "place " << id;
  }
  // Every keyframe the daemon placed sits in a listed place (or one merged away, shown by --all).
  auto all = daemon_->CliJson({"places", "--map", kMap, "--all"});
  ASSERT_TRUE(all);
  std::set<double> all_ids;
  for (const JsonValue& p : (*all)["places"].array()) all_ids.insert(p["place_id"].number());
  for (const auto& [id, n] : keyframes_of) {
    if (id != 0) {
      EXPECT_TRUE(all_ids.count(id)) << n << " keyframes in unlisted place " << id;
    }
  }
}

TEST_F(CliPlaces, PlaceShowsWhatPlacesListsWithSymmetricNeighbours) {
  std::set<double> ids;
  for (const JsonValue& p : places_->array()) ids.insert(p["place_id"].number());
  bool any_objects = false;
  for (const JsonValue& listed : places_->array()) {
    const std::string id = std::to_string(static_cast<uint64_t>(listed["place_id"].number()));
    auto shown = daemon_->CliJson({"place", id, "--map", kMap});
    ASSERT_TRUE(shown);
    const JsonValue& p = (*shown)["place"];
    EXPECT_EQ(p["place_id"].number(), listed["place_id"].number());
    EXPECT_EQ(p["keyframes"].number(), listed["keyframes"].number());
    EXPECT_EQ(Strings(p["robots"]), Strings(listed["robots"]));
    EXPECT_EQ(p["objects"].size(), listed["objects"].size());
    double previous = 1e18;
    for (const JsonValue& o : p["objects"].array()) {
      EXPECT_LE(o["count"].number(), previous) << "histogram of place " << id << " not by count";
      previous = o["count"].number();
      EXPECT_FALSE(o["name"].string().empty());
      any_objects = true;
    }
    for (const JsonValue& n : p["neighbours"].array()) {
      auto other = daemon_->CliJson({"place", std::to_string(static_cast<uint64_t>(n.number())), "--map", kMap});
      ASSERT_TRUE(other);
      std::set<double> back;
      for (const JsonValue& m : (*other)["place"]["neighbours"].array()) back.insert(m.number());
      EXPECT_TRUE(back.count(listed["place_id"].number())) << "place " << n.number() << " does not list " << id;
    }
    // The table form: the id, the category and the objects by name with their counts.
    const process::RunResult table = daemon_->Cli({"place", id, "--map", kMap});
    ASSERT_EQ(table.exit_code, 0) << table.err;
    EXPECT_NE(table.out.find("place " + id + " in map " + kMap), std::string::npos) << table.out;
    for (const JsonValue& o : p["objects"].array()) {
      EXPECT_NE(table.out.find(o["name"].string()), std::string::npos) << table.out;
    }
  }
  EXPECT_TRUE(any_objects) << "the simulated detector saw nothing in any place";
}

TEST_F(CliPlaces, PlacesTableHasARowPerPlaceWithItsTopObjects) {
  const process::RunResult table = daemon_->Cli({"places", "--map", kMap});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_EQ(table.out.rfind("PLACE", 0), 0u) << table.out;
  for (const JsonValue& p : places_->array()) {
    std::string row_start = std::to_string(static_cast<uint64_t>(p["place_id"].number()));
    bool found = false;
    std::istringstream lines(table.out);
    for (std::string line; std::getline(lines, line);) {
      std::istringstream words(line);
      std::string first;
      words >> first;
      if (first != row_start) continue;
      found = true;
      // Top objects: by count, of the classes at least two of the place's keyframes saw.
      bool first_listed = true;
      for (const JsonValue& o : p["objects"].array()) {
        const uint64_t sightings = static_cast<uint64_t>(o["sightings"].number());
        EXPECT_GE(sightings, 1u) << "the daemon counts the keyframes that saw " << o["name"].string();
        const std::string cell = o["name"].string() + " x" + std::to_string(static_cast<uint64_t>(o["count"].number()));
        if (sightings == 1) {
          EXPECT_EQ(line.find(cell), std::string::npos) << "seen once, yet a top object: " << line;
        } else if (first_listed) {
          EXPECT_NE(line.find(cell), std::string::npos) << line;
          first_listed = false;
        }
      }
      EXPECT_NE(line.find(" " + std::to_string(static_cast<uint64_t>(p["keyframes"].number())) + " "),
                std::string::npos)
          << line;
    }
    EXPECT_TRUE(found) << "no row for place " << row_start << " in\n" << table.out;
  }
}

TEST_F(CliPlaces, UnknownPlaceOrMapIsTheDaemonsNotFound) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"place", "999999", "--map", kMap}, std::vector<std::string>{"places", "--map", "nowhere"},
        std::vector<std::string>{"place", "1", "--map", "nowhere"}}) {
    const process::RunResult r = daemon_->Cli(args);
    EXPECT_EQ(r.exit_code, 1) << args[0] << " " << args[1] << ": " << r.out << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(args[1] == "999999" ? "999999" : "nowhere"), std::string::npos) << r.err;
  }
}

using render::testing::IsGrey;

// The pixel of world point (x, y) on an image drawn `scale` pixels per cell of `resolution`
// metres, whose lower-left corner is at world `origin`, `rows` high.
cv::Vec3b PixelAt(const cv::Mat& image, double x, double y, double ox, double oy, double resolution, int scale) {
  const int col = static_cast<int>(std::lround((x - ox) / resolution * scale));
  const int row = static_cast<int>(std::lround(image.rows - (y - oy) / resolution * scale));
  return image.at<cv::Vec3b>(std::clamp(row, 0, image.rows - 1), std::clamp(col, 0, image.cols - 1));
}

// Distinct colours of the placed keyframes' dots: one per place, more or less where labels cover.
std::set<std::vector<uint8_t>> PlaceColours(const cv::Mat& image, const std::vector<ListedKeyframe>& keyframes, double ox,
                                            double oy, double resolution, int scale, int* coloured, int* placed) {
  std::set<std::vector<uint8_t>> colours;
  for (const ListedKeyframe& k : keyframes) {
    if (k.place == 0) continue;
    ++*placed;
    const cv::Vec3b c = PixelAt(image, k.x, k.y, ox, oy, resolution, scale);
    if (IsGrey(c)) continue;
    ++*coloured;
    colours.insert({c[0], c[1], c[2]});
  }
  return colours;
}

TEST_F(CliPlaces, RenderDrawsThePlacesOverTheFloorPlan) {
  const std::string png = Path("over_plan.png");
  const process::RunResult r = daemon_->Cli({"render", "--map", kMap, "--png", png, "--floorplan", Path("two_rooms.png")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + png), std::string::npos) << r.out;
  const cv::Mat image = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 160 * 2);  // the plan, 2 pixels per plan pixel by default
  EXPECT_EQ(image.rows, 80 * 2);
  int coloured = 0, placed = 0;
  const auto colours = PlaceColours(image, *keyframes_, 0.0, 0.0, 0.05, 2, &coloured, &placed);
  EXPECT_GT(coloured, placed / 2) << "most placed keyframes are drawn as coloured dots";
  EXPECT_GE(colours.size(), std::min<size_t>(places_->size(), 2));
  EXPECT_LT(PixelAt(image, 4.0, 0.5, 0.0, 0.0, 0.05, 2)[0], 80);  // the plan's wall is drawn
}

TEST_F(CliPlaces, RenderWithoutAPlanSpansTheKeyframes) {
  const std::string png = Path("canvas.png");
  const process::RunResult r = daemon_->Cli({"render", "--map", kMap, "--png", png, "--resolution", "0.1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto json = JsonValue::Parse(r.out);
  ASSERT_TRUE(json) << r.out;
  EXPECT_EQ((*json)["keyframes"].number(), static_cast<double>(keyframes_->size()));
  EXPECT_EQ((*json)["places"].number(), static_cast<double>(places_->size()));
  double min_x = 1e9, min_y = 1e9, max_x = -1e9, max_y = -1e9;
  for (const ListedKeyframe& k : *keyframes_) {
    min_x = std::min(min_x, k.x), max_x = std::max(max_x, k.x);
    min_y = std::min(min_y, k.y), max_y = std::max(max_y, k.y);
  }
  const cv::Mat image = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  // A 2 m margin around the keyframes at 0.1 m per cell, 2 pixels a cell; poses print rounded.
  EXPECT_NEAR(image.cols, (max_x - min_x + 4.0) / 0.1 * 2, 4.0);
  EXPECT_NEAR(image.rows, (max_y - min_y + 4.0) / 0.1 * 2, 4.0);
  int coloured = 0, placed = 0;
  const auto colours = PlaceColours(image, *keyframes_, min_x - 2.0, min_y - 2.0, 0.1, 2, &coloured, &placed);
  EXPECT_GT(coloured, placed / 2);
  EXPECT_GE(colours.size(), std::min<size_t>(places_->size(), 2));
}

TEST_F(CliPlaces, RenderErrorsSayWhatIsWrongAndWriteNothing) {
  struct Case {
    std::vector<std::string> args;
    int exit_code;
    std::string message;  // part of stderr
  };
  std::ofstream(Path("not_a_plan.png")) << "plain text";
  const std::string png = Path("error.png");
  const std::vector<Case> cases = {
      {{"render", "--map", "nowhere", "--png", png}, 1, "nowhere"},
      {{"render", "--map", kMap, "--png", "/nonexistent/folder/out.png"}, 2, "/nonexistent/folder"},
      {{"render", "--map", kMap, "--png", png, "--floorplan", Path("missing.png")}, 2, "missing.png"},
      {{"render", "--map", kMap, "--png", png, "--floorplan", Path("not_a_plan.png")}, 1, "not_a_plan.png"},
      {{"render", "--png", png}, 2, "--map"},
  };
  for (const Case& c : cases) {
    const process::RunResult r = daemon_->Cli(c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args[2] << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(png)) << "written despite: " << r.err;
    EXPECT_FALSE(fs::exists("/nonexistent/folder/out.png"));
  }
}

}  // namespace
}  // namespace placegraph::testing
