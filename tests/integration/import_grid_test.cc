// `placegraph import-grid` against a real placegraphd on a real SQLite file: the demo's generated
// building (seed 7, as deploy/demo.sh writes build/demo/building.yaml) becomes the map's prior
// junction layer, `placegraph junctions` lists it as prior with its corridors before any robot has
// driven, through both DDS vendors, and it survives a restart; bad input stores nothing.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "client/sim/building_generator.h"
#include "client/sim/grid_io.h"
#include "client/sim/world.h"
#include "client/process/child_process.h"
#include "tests/testing/daemon_process.h"

namespace placegraph::testing {
namespace {

namespace fs = std::filesystem;

class ImportGrid : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = process::MakeTempDir("placegraph-import-grid");
    sim::BuildingOptions building;
    building.seed = 7;
    sim::LandmarkOptions landmarks;
    landmarks.seed = 7;
    auto world = sim::MakeGeneratedWorld(building, landmarks);
    ASSERT_TRUE(world.ok()) << world.status().ToString();
    generated_junctions_ = world->junctions.size();
    yaml_ = (fs::path(dir_) / "building.yaml").string();
    ASSERT_TRUE(sim::WriteMapYaml(world->grid, yaml_).ok());
    daemon_ = std::make_unique<DaemonProcess>(dir_, process::TestDomain());
    ASSERT_TRUE(daemon_->Start());
  }
  void TearDown() override {
    if (daemon_) daemon_->Stop();
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  std::string dir_;
  std::string yaml_;
  size_t generated_junctions_ = 0;
  std::unique_ptr<DaemonProcess> daemon_;
};

TEST_F(ImportGrid, DemoBuildingBecomesThePriorJunctionLayer) {
  auto imported = daemon_->CliJson({"import-grid", "--map", "building", yaml_});
  ASSERT_TRUE(imported) << daemon_->Log();
  const size_t junctions = static_cast<size_t>((*imported)["junctions"].number());
  EXPECT_GE(junctions, generated_junctions_ / 2) << "the generator made " << generated_junctions_ << " junctions";
  EXPECT_GE((*imported)["corridors"].number(), junctions - 1) << "the forks are linked along the corridors";
  EXPECT_GE((*imported)["types"]["T"].number(), 1.0);
  std::cout << "demo building (seed 7, " << generated_junctions_ << " generated junctions): imported " << junctions
            << " forks (END " << (*imported)["types"]["END"].number() << ", T " << (*imported)["types"]["T"].number()
            << ", L " << (*imported)["types"]["L"].number() << ", CROSS " << (*imported)["types"]["CROSS"].number()
            << "), " << (*imported)["corridors"].number() << " corridors\n";
  // The same import through Cyclone DDS replaces the prior with the same layer.
  daemon_->SetCliVendor("cyclonedds");
  auto again = daemon_->CliJson({"import-grid", "--map", "building", yaml_});
  ASSERT_TRUE(again) << daemon_->Log();
  EXPECT_EQ(static_cast<size_t>((*again)["junctions"].number()), junctions);

  for (const char* vendor : {"fastdds", "cyclonedds"}) {
    daemon_->SetCliVendor(vendor);
    auto layer = daemon_->CliJson({"junctions", "--map", "building"});
    ASSERT_TRUE(layer) << vendor;
    ASSERT_EQ((*layer)["junctions"].size(), junctions) << vendor;
    for (const JsonValue& j : (*layer)["junctions"].array()) {
      EXPECT_EQ(j["origin"].string(), "prior") << "no robot has driven yet";
      EXPECT_NE(j["type"].string(), "NONE");
    }
    ASSERT_GE((*layer)["edges"].size(), 1u);
    for (const JsonValue& e : (*layer)["edges"].array()) {
      EXPECT_GT(e["length_m"].number(), 0.0);
      EXPECT_GE(e["width_m"].number(), 1.0) << "corridors are at least w_min wide";
    }
  }

  // Routes run on the prior before any robot has driven: along a prior corridor, at most its length.
  daemon_->SetCliVendor("fastdds");
  auto layer = daemon_->CliJson({"junctions", "--map", "building"});
  ASSERT_TRUE(layer);
  const JsonValue& corridor = (*layer)["edges"].array().front();
  const std::string from = "junction:" + std::to_string(static_cast<uint64_t>(corridor["from"].number()));
  const std::string to = "junction:" + std::to_string(static_cast<uint64_t>(corridor["to"].number()));
  auto route = daemon_->CliJson({"route", "--map", "building", "--from", from, "--to", to});
  ASSERT_TRUE(route) << from << " -> " << to;
  ASSERT_GE((*route)["nodes"].size(), 2u);
  EXPECT_EQ((*route)["nodes"].array().front().string(), from);
  EXPECT_EQ((*route)["nodes"].array().back().string(), to);
  EXPECT_GT((*route)["length_m"].number(), 0.0);
  EXPECT_LE((*route)["length_m"].number(), corridor["length_m"].number() + 1e-6);

  ASSERT_TRUE(daemon_->Stop().has_value());
  ASSERT_TRUE(daemon_->Start());
  auto after = daemon_->CliJson({"junctions", "--map", "building"});
  ASSERT_TRUE(after);
  EXPECT_EQ((*after)["junctions"].size(), junctions) << "the prior is stored, not held in memory";
}

TEST_F(ImportGrid, MissingFileFailsAndStoresNothing) {
  const process::RunResult run = daemon_->Cli({"import-grid", "--map", "building", dir_ + "/nowhere.yaml"});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("nowhere.yaml"), std::string::npos) << run.err;
  EXPECT_NE(daemon_->Cli({"junctions", "--map", "building"}).exit_code, 0) << "no map was created";
}

TEST_F(ImportGrid, ResolutionIsForImagesOnly) {
  const process::RunResult run = daemon_->Cli({"import-grid", "--map", "building", yaml_, "--resolution", "0.1"});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("--resolution"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace placegraph::testing
