#include "service/ingest/ingest_statistics.h"

#include <gtest/gtest.h>

#include <string>

namespace placegraph::ingest {
namespace {

TEST(IngestStatistics, EverNewRobotIdsDoNotGrowTheCountersButTheTotalsCountThemAll) {
  IngestStatistics stats;
  stats.RecordAccepted("lab", "real-robot", 1);
  const size_t sent = IngestStatistics::kMaxTrackedRobots + 500;
  for (size_t i = 0; i < sent; ++i) {
    stats.RecordRejected("lab", "garbage-" + std::to_string(i), core::RejectReason::kBadQuaternion,
                         static_cast<int64_t>(10 + i));
  }
  const IngestStatistics::Snapshot s = stats.TakeSnapshot(static_cast<int64_t>(10 + sent));
  EXPECT_EQ(s.robots.size(), IngestStatistics::kMaxTrackedRobots);
  EXPECT_EQ(s.rejects_total, sent);
  EXPECT_EQ(s.keyframes_total, 1u);
  bool real = false, newest = false, oldest = false;
  for (const core::RobotStatus& r : s.robots) {
    real |= r.robot_id == "real-robot";
    newest |= r.robot_id == "garbage-" + std::to_string(sent - 1);
    oldest |= r.robot_id == "garbage-0";
  }
  EXPECT_TRUE(real) << "a robot with accepted keyframes outlasts rejected-only ids, though seen first";
  EXPECT_TRUE(newest);
  EXPECT_FALSE(oldest) << "the least recently seen rejected-only id made room";
}

}  // namespace
}  // namespace placegraph::ingest
