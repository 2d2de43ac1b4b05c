// `placegraph localize` through a real placegraphd on each DDS vendor: a building's corridor grid
// imported as its prior junction layer, then paths driven through it come back top-1 from their
// observation file, and bad observations, an unknown map and a map without junctions get their error.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "client/cli/observation_file.h"
#include "client/client.h"
#include "client/process/child_process.h"
#include "client/sim/prior_corridor_grid.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {
namespace {

constexpr char kMap[] = "localize";

std::string WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

class LocalizeDaemon : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    vendor_ = GetParam();
    dir_ = process::MakeTempDir("placegraph-localize-" + vendor_);
    daemon_ = std::make_unique<DaemonProcess>(dir_, process::TestDomain(), std::vector<std::string>{"--dds", vendor_});
    daemon_->SetCliVendor(vendor_);
    ASSERT_TRUE(daemon_->Start()) << daemon_->Log();
    ClientOptions options;
    options.vendor = vendor_ == "cyclonedds" ? transport::Vendor::kCycloneDds : transport::Vendor::kFastDds;
    options.domain_id = daemon_->domain();
    options.require_loopback = true;
    options.request_timeout = std::chrono::seconds(10);
    auto client = Client::Create(options);
    ASSERT_TRUE(client.ok()) << client.status().ToString();
    client_ = std::move(*client);
    grid_ = sim::MakePriorCorridorGrid(kMap, {.columns = 6, .rows = 5, .seed = 7});
    Result<core::ImportPriorReply> imported = client_->ImportPrior(grid_);
    ASSERT_TRUE(imported.ok() && imported->status.ok())
        << (imported.ok() ? imported->status.ToString() : imported.status().ToString());
  }

  std::string vendor_, dir_;
  std::unique_ptr<DaemonProcess> daemon_;
  std::unique_ptr<Client> client_;
  core::ImportPriorRequest grid_;
};

TEST_P(LocalizeDaemon, DrivenPathsComeBackFirst) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const std::vector<size_t> walk = sim::RandomWalk(grid_, 3, seed);
    const std::string file = WriteFile(dir_ + "/walk-" + std::to_string(seed) + ".json",
                                       cli::FormatObservation(sim::ObserveWalk(grid_, walk)));
    auto reply = daemon_->CliJson({"localize", "--map", kMap, "--observation", file, "--top", "3"});
    ASSERT_TRUE(reply) << daemon_->Log();
    const auto& hypotheses = (*reply)["hypotheses"].array();
    ASSERT_FALSE(hypotheses.empty());
    ASSERT_LE(hypotheses.size(), 3u);
    std::vector<uint64_t> best, truth;
    for (const JsonValue& id : hypotheses[0]["junctions"].array()) best.push_back(static_cast<uint64_t>(id.number()));
    for (size_t index : walk) truth.push_back(sim::PriorJunctionId(index));
    EXPECT_EQ(best, truth) << "walk seed " << seed;
    for (size_t i = 1; i < hypotheses.size(); ++i) {
      EXPECT_LE(hypotheses[i]["weight"].number(), hypotheses[0]["weight"].number());
    }
    // The robot stands at the walk's last junction.
    EXPECT_NEAR(hypotheses[0]["x"].number(), grid_.junctions[walk.back()].x, 1.0);
    EXPECT_NEAR(hypotheses[0]["y"].number(), grid_.junctions[walk.back()].y, 1.0);
  }
  const std::string file = WriteFile(dir_ + "/table.json", cli::FormatObservation(sim::ObserveWalk(grid_, sim::RandomWalk(grid_, 2, 9))));
  const process::RunResult table = daemon_->Cli({"localize", "--map", kMap, "--observation", file});
  EXPECT_EQ(table.exit_code, 0) << table.err;
  EXPECT_EQ(table.out.rfind("RANK", 0), 0u) << table.out;
  std::printf("%s localize:\n%s", vendor_.c_str(), table.out.c_str());
}

TEST_P(LocalizeDaemon, BadObservationsAndMapsGetTheirErrors) {
  core::LocalizeRequest request = sim::ObserveWalk(grid_, sim::RandomWalk(grid_, 2, 3));
  request.steps[0].travelled_m = -4;
  Result<core::LocalizeReply> reply = client_->Localize(request);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  EXPECT_EQ(reply->error, core::LocalizeError::kBadValue) << reply->status.ToString();
  EXPECT_EQ(reply->status.code(), ErrorCode::kInvalidArgument);
  const std::string negative = WriteFile(dir_ + "/negative.json", cli::FormatObservation(request));
  const process::RunResult refused = daemon_->Cli({"localize", "--map", kMap, "--observation", negative});
  EXPECT_EQ(refused.exit_code, 1) << refused.out;
  EXPECT_NE(refused.err.find("placegraph: "), std::string::npos) << refused.err;

  request.steps.clear();
  reply = client_->Localize(request);
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(reply->error, core::LocalizeError::kEmptyPath) << reply->status.ToString();

  request = sim::ObserveWalk(grid_, sim::RandomWalk(grid_, 2, 3));
  request.map_id = "no-such-map";
  reply = client_->Localize(request);
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(reply->error, core::LocalizeError::kUnknownMap);
  EXPECT_EQ(reply->status.message(), "unknown map 'no-such-map'");
  const std::string good = WriteFile(dir_ + "/good.json", cli::FormatObservation(request));
  const process::RunResult unknown = daemon_->Cli({"localize", "--map", "no-such-map", "--observation", good});
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("unknown map 'no-such-map'"), std::string::npos) << unknown.err;

  ASSERT_EQ(daemon_->Cli({"map", "create", "bare"}).exit_code, 0);
  request.map_id = "bare";
  reply = client_->Localize(request);
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(reply->error, core::LocalizeError::kNoJunctionLayer) << reply->status.ToString();

  // A file that is no observation is a usage error, before any query.
  const std::string broken = WriteFile(dir_ + "/broken.json", "{\"steps\": [{\"travelled\": 3}]}");
  const process::RunResult usage = daemon_->Cli({"localize", "--map", kMap, "--observation", broken});
  EXPECT_EQ(usage.exit_code, 2);
  EXPECT_NE(usage.err.find("steps[0].travelled: unknown key"), std::string::npos) << usage.err;
  // None of it stopped the daemon.
  EXPECT_EQ(daemon_->Cli({"status"}).exit_code, 0) << daemon_->Log();
}

INSTANTIATE_TEST_SUITE_P(Vendors, LocalizeDaemon, ::testing::Values("fastdds", "cyclonedds"));

}  // namespace
}  // namespace placegraph::testing
