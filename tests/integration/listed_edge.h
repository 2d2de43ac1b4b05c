// What the edge-state tests read through the CLI: one edge's row of `placegraph edge list --json`
// (the edges with a state: blocked, restricted or timed), and a generated building written as a
// ROS map YAML for `placegraph import-grid` (a prior corridor layer before any robot drove).
#ifndef PLACEGRAPH_TESTS_INTEGRATION_LISTED_EDGE_H_
#define PLACEGRAPH_TESTS_INTEGRATION_LISTED_EDGE_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "client/sim/building_generator.h"
#include "client/sim/grid_io.h"
#include "client/sim/world.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {

// The row of `edge` in map `map_id`'s edge list; nullopt when the list fails or lacks it.
inline std::optional<JsonValue> ListedEdge(DaemonProcess& daemon, const std::string& map_id, uint64_t edge) {
  auto list = daemon.CliJson({"edge", "list", "--map", map_id, "--json"});
  if (!list) return std::nullopt;
  for (const JsonValue& e : (*list)["edges"].array()) {
    if (static_cast<uint64_t>(e["edge_id"].number()) == edge) return e;
  }
  return std::nullopt;
}

// The generated building of `seed` written to DIR/building.yaml (+ .pgm); its path, or the error.
inline Result<std::string> WriteGeneratedBuildingYaml(const std::string& dir, uint64_t seed) {
  sim::BuildingOptions building;
  building.seed = seed;
  auto world = sim::MakeGeneratedWorld(building, sim::LandmarkOptions{.seed = seed});
  if (!world.ok()) return world.status();
  const std::string yaml = (std::filesystem::path(dir) / "building.yaml").string();
  if (Status s = sim::WriteMapYaml(world->grid, yaml); !s.ok()) return s;
  return yaml;
}

}  // namespace placegraph::testing

#endif  // PLACEGRAPH_TESTS_INTEGRATION_LISTED_EDGE_H_
