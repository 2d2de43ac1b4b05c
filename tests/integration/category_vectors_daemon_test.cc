// Place categories from robots' scene classifier vectors through a real placegraphd, on each DDS
// vendor: a map created with its own category list, two simulated robots sending a vector with
// each keyframe (right 60 % of the frames), places labelled with the filtered category (better than
// the frames themselves), a vector of the wrong length or sum refused and counted with nothing
// stored, and the same labels after a restart.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "client/client.h"
#include "client/eval/daemon_map_reader.h"
#include "client/process/child_process.h"
#include "client/sim/run_category_vectors.h"
#include "client/sim/simulation_run.h"
#include "tests/integration/publish_fleet.h"
#include "tests/integration/settled_places.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {
namespace {

using transport::Vendor;
constexpr char kMap[] = "cats";
// The default list reversed: the map's own order, which the robots' vectors follow.
const std::vector<std::string> kCategories = {"storage", "washroom", "hall", "lab",
                                              "meeting_room", "kitchen", "corridor", "office"};

std::string VendorFlag(Vendor vendor) { return vendor == Vendor::kFastDds ? "fastdds" : "cyclonedds"; }

std::string Joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ",") + n;
  return text;
}

// What `placegraph places --json` says of each place's category.
using Label = std::tuple<std::string, double, double>;  // category, vectors, probability
std::map<uint64_t, Label> Labels(const JsonValue& places) {
  std::map<uint64_t, Label> out;
  for (const JsonValue& p : places["places"].array()) {
    out[static_cast<uint64_t>(p["place_id"].number())] = {p["category"].string(), p["category_vectors"].number(),
                                                          p["category_probability"].number()};
  }
  return out;
}

std::unique_ptr<Client> MakeClient(int domain, Vendor vendor, const std::string& name) {
  ClientOptions options;
  options.domain_id = domain;
  options.require_loopback = true;
  options.vendor = vendor;
  options.participant_name = name;
  auto client = Client::Create(options);
  return client.ok() ? std::move(client).value() : nullptr;
}

// The reject `client` heard for robot `robot` with `reason`, waiting up to 10 s.
std::optional<core::Reject> AwaitReject(Client& client, const std::string& robot, core::RejectReason reason) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    for (const core::Reject& r : client.Rejects()) {
      if (r.robot_id == robot && r.reason == reason) return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return std::nullopt;
}

// The robot's refusals for `reason`, in every map (status lists them per map and robot).
uint64_t RejectCount(const JsonValue& status, const std::string& robot, const std::string& reason) {
  uint64_t count = 0;
  for (const JsonValue& c : status["reject_counts"].array()) {
    if (c["robot_id"].string() == robot && c["reason"].string() == reason) count += static_cast<uint64_t>(c["count"].number());
  }
  return count;
}

class CategoryVectorsDaemon : public ::testing::TestWithParam<Vendor> {};

TEST_P(CategoryVectorsDaemon, PlacesTakeTheFilteredCategoryBadVectorsAreRefusedAndARestartKeepsLabels) {
  const Vendor vendor = GetParam();
  constexpr uint64_t kSeed = 1;
  auto run = SmallBuildingFleetRun(kSeed, kMap);
  ASSERT_TRUE(run.ok()) << run.status().ToString();
  auto vectors = sim::DrawRunCategoryVectors(*run, kCategories, sim::CategoryVectorOptions{.accuracy = 0.6}, kSeed);
  ASSERT_TRUE(vectors.ok()) << vectors.status().ToString();
  ASSERT_GT(vectors->vectors.size(), 100u);

  const int domain = process::TestDomain(vendor == Vendor::kFastDds ? 0 : 1);
  const std::string dir = process::MakeTempDir("placegraph-category-vectors");
  DaemonProcess daemon(dir, domain, {"--dds", VendorFlag(vendor)});
  daemon.SetCliVendor(VendorFlag(vendor));
  ASSERT_TRUE(daemon.Start()) << daemon.Log();
  const process::RunResult created =
      daemon.Cli({"map", "create", kMap, "--categories", Joined(kCategories), "--category-prior", "corridor=0.2"});
  ASSERT_EQ(created.exit_code, 0) << created.out << created.err;
  ASSERT_EQ(daemon.Cli({"map", "create", "two", "--categories", "office,lab"}).exit_code, 0);
  ASSERT_TRUE(PublishFleet(*run, domain, vendor, "categories-test", &vectors->vectors).ok());

  auto places = SettledPlaces(daemon, kMap);
  ASSERT_TRUE(places.has_value());
  const std::map<uint64_t, Label> before = Labels(*places);

  // Frames whose place carries their true category, against frames whose own largest entry is it.
  auto reader = MakeClient(domain, vendor, "categories-reader");
  ASSERT_TRUE(reader);
  auto map = eval::ReadDaemonMap(*reader, kMap);
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  size_t frames = 0, ml_right = 0, labelled_right = 0, labelled_places = 0;
  for (const auto& [keyframe, vector] : vectors->vectors) {
    const size_t truth = vectors->truth.at(keyframe);
    const auto& p = vector.probabilities;
    ++frames;
    ml_right += static_cast<size_t>(std::max_element(p.begin(), p.end()) - p.begin()) == truth ? 1 : 0;
    auto place = map->map.place_of.find(keyframe);
    if (place == map->map.place_of.end() || !before.count(place->second)) continue;
    labelled_right += std::get<0>(before.at(place->second)) == kCategories[truth] ? 1 : 0;
  }
  for (const auto& [id, label] : before) labelled_places += std::get<1>(label) > 0 ? 1 : 0;
  const double ml = static_cast<double>(ml_right) / frames, filtered = static_cast<double>(labelled_right) / frames;
  std::printf("%zu frames: maximum likelihood %.3f, placegraphd's place labels %.3f, %zu places labelled\n", frames, ml,
              filtered, labelled_places);
  EXPECT_GT(labelled_places, 5u);
  EXPECT_NEAR(ml, 0.6, 0.06) << "the simulated classifier is right 60 % of the frames";
  EXPECT_GT(filtered, ml + 0.15) << "the filtered labels are no better than the frames";
  for (const auto& [id, label] : before) {
    if (std::get<1>(label) > 0) {
      EXPECT_TRUE(std::find(kCategories.begin(), kCategories.end(), std::get<0>(label)) != kCategories.end());
      EXPECT_GT(std::get<2>(label), 0.0);
      EXPECT_LE(std::get<2>(label), 1.0);
    }
  }

  // Bad vectors: refused by reason, counted, nothing stored.
  auto robot = MakeClient(domain, vendor, "categories-bad-robot");
  ASSERT_TRUE(robot);
  // Rejects are VOLATILE: the robot hears them once its reader matched the daemon's writer, which
  // discovery does about when a first request is answered.
  ASSERT_TRUE(robot->GetStatus().ok());
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const std::string& robot_id = run->robots[0].robot_id;
  const uint64_t keyframe = run->robots[0].keyframes.back().keyframe_id;
  ASSERT_TRUE(robot->PublishCategoryVector({kMap, robot_id, keyframe, 0, {0.5f, 0.5f}}).ok());
  auto short_vector = AwaitReject(*robot, robot_id, core::RejectReason::kBadCategoryVector);
  ASSERT_TRUE(short_vector.has_value());
  EXPECT_EQ(short_vector->kind, core::SampleKind::kCategoryVector);
  EXPECT_NE(short_vector->message.find("the map has 8 categories"), std::string::npos) << short_vector->message;
  ASSERT_TRUE(robot->PublishCategoryVector({"two", robot_id, 1, 0, std::vector<float>(8, 0.125f)}).ok());
  ASSERT_TRUE(robot->PublishCategoryVector({kMap, robot_id, keyframe, 0, std::vector<float>(8, 0.5f)}).ok());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  uint64_t counted = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    auto status = daemon.CliJson({"status", "--json"});
    ASSERT_TRUE(status.has_value());
    counted = RejectCount(*status, robot_id, "bad_category_vector");
    if (counted >= 3) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_EQ(counted, 3u) << "a short vector, one of the wrong length for map two, one summing to 4";
  auto unchanged = SettledPlaces(daemon, kMap);
  ASSERT_TRUE(unchanged.has_value());
  EXPECT_EQ(Labels(*unchanged), before);
  robot.reset();
  reader.reset();

  // A restart rebuilds the same labels from the file.
  ASSERT_EQ(daemon.Stop(), 0) << daemon.Log();
  ASSERT_TRUE(daemon.Start()) << daemon.Log();
  auto after = SettledPlaces(daemon, kMap);
  ASSERT_TRUE(after.has_value());
  EXPECT_EQ(Labels(*after), before);
  if (!::testing::Test::HasFailure()) process::RemoveTree(dir);  // kept for a look when it failed
}

INSTANTIATE_TEST_SUITE_P(BothVendors, CategoryVectorsDaemon, ::testing::Values(Vendor::kFastDds, Vendor::kCycloneDds),
                         [](const auto& info) { return VendorFlag(info.param); });

}  // namespace
}  // namespace placegraph::testing
