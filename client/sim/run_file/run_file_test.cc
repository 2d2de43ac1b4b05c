#include "client/sim/run_file/run_file.h"

#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"

namespace placegraph::sim::run_file {
namespace {

using sim::testing::TempDir;

const sim::World& SmallWorld() { return sim::testing::SmallWorld(6); }

sim::SimulationOptions Options(uint64_t seed) {
  sim::SimulationOptions o;
  o.seed = seed;
  o.fleet.tour.num_robots = 2;
  o.fleet.robot.attach_descriptors = true;
  o.slam.noise_xy_m = 0.02;
  o.slam.lost_probability = 0.01;
  o.slam.descriptor_bit_flip = 0.01;
  o.detections.delay_keyframes = 2;
  return o;
}

const sim::SimulationRun& SampleRun() {
  static const sim::SimulationRun run = [] {
    auto r = sim::SimulateRun(SmallWorld(), Options(5));
    EXPECT_TRUE(r.ok()) << r.status().ToString();
    return std::move(r).value();
  }();
  return run;
}

std::string FileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(RunFile, SameSeedAndOptionsGiveAByteIdenticalFile) {
  const TempDir dir;
  auto again = sim::SimulateRun(SmallWorld(), Options(5));
  ASSERT_TRUE(again.ok());
  ASSERT_TRUE(WriteRunFile(SampleRun(), dir.path() / "a.run").ok());
  ASSERT_TRUE(WriteRunFile(*again, dir.path() / "b.run").ok());
  const std::string a = FileBytes(dir.path() / "a.run");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_EQ(a, FileBytes(dir.path() / "b.run"));

  auto other = sim::SimulateRun(SmallWorld(), Options(6));
  ASSERT_TRUE(other.ok());
  EXPECT_NE(SerializeRunFile(*other), a);
}

TEST(RunFile, WriteThenReadGivesTheSameRun) {
  const TempDir dir;
  const auto path = dir.path() / "run.pb";
  ASSERT_TRUE(WriteRunFile(SampleRun(), path).ok());
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "run.pb.tmp"));
  const Result<sim::SimulationRun> read = ReadRunFile(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const sim::SimulationRun& a = SampleRun();
  const sim::SimulationRun& b = *read;
  EXPECT_EQ(b.world_name, a.world_name);
  EXPECT_EQ(b.map_id, a.map_id);
  EXPECT_EQ(b.seed, 5u);
  ASSERT_EQ(b.robots.size(), a.robots.size());
  size_t kinds[4] = {0, 0, 0, 0};
  for (size_t r = 0; r < a.robots.size(); ++r) {
    ASSERT_EQ(b.robots[r].events.size(), a.robots[r].events.size());
    ASSERT_EQ(b.robots[r].keyframes.size(), a.robots[r].keyframes.size());
    for (size_t e = 0; e < a.robots[r].events.size(); ++e) {
      const sim::SimulationEvent& x = a.robots[r].events[e];
      const sim::SimulationEvent& y = b.robots[r].events[e];
      ASSERT_EQ(x.message.index(), y.message.index());
      ++kinds[x.message.index()];
      EXPECT_EQ(x.publish_ns, y.publish_ns);
      if (const auto* k = x.keyframe()) {
        EXPECT_EQ(k->keyframe_id, y.keyframe()->keyframe_id);
        EXPECT_EQ(k->stamp_ns, y.keyframe()->stamp_ns);
        EXPECT_EQ(k->pose.translation, y.keyframe()->pose.translation);
        EXPECT_EQ(k->pose.rotation.coeffs(), y.keyframe()->pose.rotation.coeffs());
        EXPECT_EQ(k->tracking, y.keyframe()->tracking);
        EXPECT_EQ(k->landmark_ids, y.keyframe()->landmark_ids);
        EXPECT_EQ(k->descriptors, y.keyframe()->descriptors);
      } else if (const auto* d = x.detections()) {
        ASSERT_EQ(d->detections.size(), y.detections()->detections.size());
        EXPECT_EQ(d->keyframe_id, y.detections()->keyframe_id);
        for (size_t i = 0; i < d->detections.size(); ++i) {
          EXPECT_EQ(d->detections[i].class_id, y.detections()->detections[i].class_id);
          EXPECT_EQ(d->detections[i].bearing_rad, y.detections()->detections[i].bearing_rad);
          EXPECT_EQ(d->detections[i].confidence, y.detections()->detections[i].confidence);
        }
      } else if (const auto* s = x.scan()) {
        EXPECT_EQ(s->ranges_m, y.scan()->ranges_m);
        EXPECT_EQ(s->qualities, y.scan()->qualities);
        EXPECT_EQ(s->angle_min_rad, y.scan()->angle_min_rad);
      } else if (const auto* l = x.loop_closure()) {
        EXPECT_EQ(l->matched_robot_id, y.loop_closure()->matched_robot_id);
        EXPECT_EQ(l->matched_keyframe_id, y.loop_closure()->matched_keyframe_id);
        EXPECT_EQ(l->relative_pose.translation, y.loop_closure()->relative_pose.translation);
      }
    }
    for (size_t k = 0; k < a.robots[r].keyframes.size(); ++k) {
      const sim::KeyframeTruth& x = a.robots[r].keyframes[k];
      const sim::KeyframeTruth& y = b.robots[r].keyframes[k];
      EXPECT_EQ(x.keyframe_id, y.keyframe_id);
      EXPECT_EQ(x.room_label, y.room_label);
      EXPECT_EQ(x.junction, y.junction);
      EXPECT_EQ(x.true_pose.translation, y.true_pose.translation);
      EXPECT_EQ(x.detection_object_ids, y.detection_object_ids);
    }
  }
  for (const size_t n : kinds) EXPECT_GT(n, 0u);  // every message kind went through the file
  ASSERT_EQ(b.truth.rooms.size(), a.truth.rooms.size());
  for (size_t i = 0; i < a.truth.rooms.size(); ++i) {
    EXPECT_EQ(b.truth.rooms[i].category, a.truth.rooms[i].category);
    EXPECT_EQ(b.truth.rooms[i].name, a.truth.rooms[i].name);
  }
  ASSERT_EQ(b.truth.objects.size(), a.truth.objects.size());
  for (size_t i = 0; i < a.truth.objects.size(); ++i) {
    EXPECT_EQ(b.truth.objects[i].class_id, a.truth.objects[i].class_id);
    EXPECT_EQ(b.truth.objects[i].position, a.truth.objects[i].position);
  }
  EXPECT_EQ(b.truth.junctions.size(), a.truth.junctions.size());
  EXPECT_EQ(b.truth.grid, a.truth.grid);
  EXPECT_EQ(b.truth.labels, a.truth.labels);
  EXPECT_EQ(SerializeRunFile(b), SerializeRunFile(a));
}

TEST(RunFile, MissingFileIsNotFoundAndNamesIt) {
  const TempDir dir;
  const auto read = ReadRunFile(dir.path() / "none.run");
  EXPECT_EQ(read.status().code(), ErrorCode::kNotFound);
  EXPECT_NE(read.status().message().find("none.run"), std::string::npos);
}

TEST(RunFile, GarbageTruncationAndOtherVersionsAreInvalid) {
  EXPECT_EQ(ParseRunFile("\xff\xff\xff garbage").status().code(), ErrorCode::kInvalidArgument);
  const std::string bytes = SerializeRunFile(SampleRun());
  EXPECT_EQ(ParseRunFile(std::string_view(bytes).substr(0, bytes.size() / 2)).status().code(),
            ErrorCode::kInvalidArgument);
  // Field 1 (format_version), varint 2.
  const auto other = ParseRunFile(std::string("\x08\x02", 2));
  EXPECT_EQ(other.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(other.status().message().find("version 2"), std::string::npos);
}

// placegraph-fuzz-run-file: format version 1 and a field 5 with no grid in it (so resolution 0)
// stopped the reader on OccupancyGrid's assert (tests/fuzz/regressions/run-file/).
TEST(RunFile, ARasterWithoutAResolutionIsInvalid) {
  const auto run = ParseRunFile(std::string("\x08\x01\x28\x01", 4));
  EXPECT_EQ(run.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(run.status().message(), "grid raster needs a finite resolution > 0 and a finite origin");
}

TEST(RunFile, UnwritablePathIsUnavailable) {
  const TempDir dir;
  const Status s = WriteRunFile(SampleRun(), dir.path() / "no" / "such" / "dir" / "x.run");
  EXPECT_EQ(s.code(), ErrorCode::kUnavailable);
}

}  // namespace
}  // namespace placegraph::sim::run_file
