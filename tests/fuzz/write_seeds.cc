// placegraph-fuzz-seeds DIR: writes each fuzz target's seed corpus into DIR/<target>/, made by the
// product's own writers (so the seeds follow the formats as they change): one encoded sample of
// each ingest type per vendor, a snapshot, a run file, the default config, an observation file.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "client/cli/observation_file.h"
#include "client/sim/run_file/run_file.h"
#include "service/daemon/daemon_options.h"
#include "service/snapshot/snapshot_codec.h"
#include "service/snapshot/snapshot_test_data.h"
#include "service/transport/cyclonedds/sample_codec.h"
#include "service/transport/fastdds/sample_codec.h"

namespace placegraph::fuzz {
namespace {

namespace fs = std::filesystem;

core::Pose Turned(double x, double y, double yaw) {
  core::Pose pose;
  pose.translation = {x, y, 0.0};
  pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return pose;
}

// One valid sample of each ingest topic, in the fuzz targets' order (ingest_cdr_fuzz.h).
std::vector<transport::WireMessage> IngestSamples() {
  core::Keyframe keyframe;
  keyframe.map_id = "floor-3";
  keyframe.robot_id = "robot-a";
  keyframe.keyframe_id = 7;
  keyframe.stamp_ns = 1'700'000'000'000'000'000;
  keyframe.pose = Turned(1.5, -2.0, 0.4);
  keyframe.landmark_ids = {11, 12};
  keyframe.descriptors.assign(2 * core::kDescriptorBytes, 0x5a);
  core::DetectionSet detections;
  detections.map_id = keyframe.map_id;
  detections.robot_id = keyframe.robot_id;
  detections.keyframe_id = 7;
  detections.detections.push_back({56, 0.9f, 0.5f, 0.5f, 0.2f, 0.3f, 0.1f});
  core::Scan scan;
  scan.map_id = keyframe.map_id;
  scan.robot_id = keyframe.robot_id;
  scan.scan_id = 3;
  scan.keyframe_id = 7;
  scan.pose = keyframe.pose;
  scan.angle_min_rad = -1.5f;
  scan.angle_increment_rad = 0.5f;
  scan.range_max_m = 20.f;
  scan.ranges_m = {1.f, 2.f, 3.f, 4.f, 5.f, 6.f, 7.f};
  scan.qualities.assign(scan.ranges_m.size(), 1.f);
  core::LoopClosure closure;
  closure.map_id = keyframe.map_id;
  closure.robot_id = keyframe.robot_id;
  closure.keyframe_id = 7;
  closure.matched_robot_id = "robot-b";
  closure.matched_keyframe_id = 2;
  closure.relative_pose = Turned(0.1, 0.2, 0.05);
  closure.score = 0.75f;
  core::EdgeStateReport edge_state;
  edge_state.map_id = keyframe.map_id;
  edge_state.robot_id = keyframe.robot_id;
  edge_state.edge_id = 12;
  edge_state.blocked = true;
  edge_state.reason = "door closed";
  edge_state.stamp_ns = keyframe.stamp_ns;
  core::CategoryVector vector;
  vector.map_id = keyframe.map_id;
  vector.robot_id = keyframe.robot_id;
  vector.keyframe_id = 7;
  vector.stamp_ns = keyframe.stamp_ns;
  vector.probabilities = {0.5f, 0.2f, 0.1f, 0.05f, 0.05f, 0.05f, 0.03f, 0.02f};  // the default 8
  return {keyframe, detections, scan, closure, edge_state, vector};
}

sim::SimulationRun SmallRun() {
  sim::SimulationRun run;
  run.world_name = "seed-world";
  run.map_id = "floor-3";
  run.seed = 1;
  sim::RobotRun robot;
  robot.robot_id = "robot-a";
  const std::vector<transport::WireMessage> samples = IngestSamples();
  robot.events.push_back({10, std::get<core::Keyframe>(samples[0])});
  robot.events.push_back({20, std::get<core::DetectionSet>(samples[1])});
  robot.events.push_back({30, std::get<core::Scan>(samples[2])});
  sim::KeyframeTruth truth;
  truth.keyframe_id = 7;
  truth.true_pose = Turned(1.5, -2.0, 0.4);
  truth.room_label = 1;
  truth.detection_object_ids = {1};
  robot.keyframes.push_back(truth);
  run.robots.push_back(robot);
  sim::GridGeometry geometry;
  geometry.width = 3;
  geometry.height = 2;
  run.truth.grid = sim::OccupancyGrid(geometry, sim::CellState::kFree);
  run.truth.labels = sim::RoomLabelImage(geometry);
  run.truth.labels.set({1, 1}, 1);
  run.truth.rooms.push_back({1, "room-1", sim::RoomCategory::kOffice, 1.0, {0.05, 0.05}});
  return run;
}

bool Write(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary | std::ios::trunc);
  out << bytes;
  return static_cast<bool>(out);
}

constexpr size_t kConfigPieceBytes = 1500;  // below the -max_len of 2048 bench/fuzz/run.sh gives

std::string FileText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace
}  // namespace placegraph::fuzz

int main(int argc, char** argv) {
  using namespace placegraph;
  using namespace placegraph::fuzz;
  if (argc != 2) {
    std::fprintf(stderr, "usage: placegraph-fuzz-seeds DIR\n");
    return 2;
  }
  const fs::path root = argv[1];
  bool ok = true;
  const char* topics[] = {"keyframe", "detections", "scan", "loop_closure", "edge_state", "category_vector"};
  const std::vector<transport::WireMessage> samples = IngestSamples();
  for (size_t i = 0; i < samples.size(); ++i) {
    const std::string kind(1, static_cast<char>(i));  // the targets' first byte picks the topic
    ok &= Write(root / "fastdds-ingest", topics[i], kind + transport::fastdds::EncodeSample(samples[i]));
    ok &= Write(root / "cyclonedds-ingest", topics[i], kind + transport::cyclonedds::EncodeSample(samples[i]));
    // placegraph-fuzz-validation reads its type choice from the input's last byte.
    ok &= Write(root / "validation", topics[i], std::string(96, '\x3c') + kind);
  }
  ok &= Write(root / "snapshot", "test_snapshot", snapshot::EncodeSnapshot(snapshot::TestSnapshot()));
  ok &= Write(root / "run-file", "small_run", sim::run_file::SerializeRunFile(SmallRun()));
  const std::string defaults = options::FormatConfig(daemon::DescribeDaemonOptions(daemon::DaemonOptions{}));
  ok &= Write(root / "daemon-config", "defaults.conf", defaults);
  // The same in pieces under bench/fuzz/run.sh's -max_len for this target, so every key is in a
  // seed libFuzzer keeps whole.
  int piece = 0;
  for (size_t begin = 0; begin < defaults.size(); ++piece) {
    size_t end = std::min(defaults.size(), begin + kConfigPieceBytes);
    if (end < defaults.size()) end = defaults.rfind('\n', end - 1) + 1;
    if (end <= begin) end = std::min(defaults.size(), begin + kConfigPieceBytes);
    ok &= Write(root / "daemon-config", "defaults-" + std::to_string(piece) + ".conf", defaults.substr(begin, end - begin));
    begin = end;
  }
  ok &= Write(root / "daemon-config", "placegraphd.conf", FileText(fs::path(PLACEGRAPH_SOURCE_DIR) / "deploy/placegraphd.conf"));
  const std::string example = FileText(fs::path(PLACEGRAPH_SOURCE_DIR) / "data/examples/observation.json");
  ok &= Write(root / "observation-file", "example.json", example);
  if (auto request = cli::ParseObservation(example); request.ok()) {
    ok &= Write(root / "observation-file", "formatted.json", cli::FormatObservation(*request));
  } else {
    ok = false;
  }
  if (!ok) std::fprintf(stderr, "placegraph-fuzz-seeds: could not write every seed under %s\n", argv[1]);
  return ok ? 0 : 1;
}
