#include <gtest/gtest.h>

#include "client/cli/command_interface.h"
#include "client/cli/printed_reply.h"

namespace placegraph::cli {
namespace {

core::MapQueryReply TwoMapsReply() {
  core::MapQueryReply reply;
  reply.uptime_s = 303.5;
  reply.keyframes_total = 130;
  reply.rejects_total = 4;
  reply.service_time_ns = 1'714'564'800'000'000'000;
  reply.resident_bytes = 96 << 20;
  reply.pending_samples = 12;
  reply.pending_bytes = 3 << 19;
  reply.mapping_queue = 7;
  reply.robots.push_back({.map_id = "lab",
                          .robot_id = "r1",
                          .keyframes_stored = 120,
                          .last_keyframe_id = 121,
                          .rejects = 3,
                          .ingest_rate_hz = 2.5,
                          .last_seen_ns = 1'714'564'800'000'000'000});
  reply.robots.push_back({.map_id = "hall",
                          .robot_id = "r\"2",
                          .keyframes_stored = 10,
                          .last_keyframe_id = 10,
                          .rejects = 1,
                          .ingest_rate_hz = 0.25});
  reply.reject_counts.push_back(
      {.robot_id = "r1", .reason = core::RejectReason::kNonFinitePose, .count = 3});
  reply.reject_counts.push_back(
      {.robot_id = "r\"2", .reason = core::RejectReason::kKeyframeIdRegression, .count = 1});
  return reply;
}

TEST(StatusCommand, JsonHoldsTotalsRobotsAndRejectReasonNames) {
  EXPECT_EQ(PrintedReply(*CreateStatusCommand(), TwoMapsReply(), {"--json"}),
            R"({"uptime_s":303.5,"keyframes_total":130,"rejects_total":4,"robot_count":2,"reject_pair_count":2,)"
            R"("service_time_ns":1714564800000000000,"resident_bytes":100663296,"pending_samples":12,)"
            R"("pending_bytes":1572864,"mapping_queue":7,"robots":[)"
            R"({"map_id":"lab","robot_id":"r1","keyframes_stored":120,"last_keyframe_id":121,)"
            R"("ingest_rate_hz":2.5,"rejects":3,"last_seen_ns":1714564800000000000},)"
            R"({"map_id":"hall","robot_id":"r\"2","keyframes_stored":10,"last_keyframe_id":10,)"
            R"("ingest_rate_hz":0.25,"rejects":1,"last_seen_ns":0}],"reject_counts":[)"
            R"({"robot_id":"r1","reason":"non_finite_pose","count":3},)"
            R"({"robot_id":"r\"2","reason":"keyframe_id_regression","count":1}],"undecodable_total":0,"undecodable":[]})"
            "\n");
}

TEST(StatusCommand, MapFlagKeepsOnlyThatMapsRobotsAndTheirRejects) {
  const std::string json =
      PrintedReply(*CreateStatusCommand(), TwoMapsReply(), {"--map", "hall", "--json"});
  EXPECT_NE(json.find(R"("map_id":"hall","robots":[{"map_id":"hall")"), std::string::npos) << json;
  EXPECT_EQ(json.find(R"("robot_id":"r1")"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("reason":"keyframe_id_regression")"), std::string::npos) << json;
  EXPECT_EQ(json.find("non_finite_pose"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("keyframes_total":130)"), std::string::npos) << json;
}

TEST(StatusCommand, TablesShowRobotsTotalsAndRejectsByReason) {
  EXPECT_EQ(PrintedReply(*CreateStatusCommand(), TwoMapsReply(), {}),
            "uptime 5m 03s, keyframes accepted 130, rejects 4\n"
            "memory 96.0 MiB resident, 12 samples waiting for keyframes (1.5 MiB), 7 queued for "
            "mapping\n"
            "\n"
            "MAP   ROBOT  KEYFRAMES  LAST ID  RATE HZ  REJECTS\n"
            "----  -----  ---------  -------  -------  -------\n"
            "lab   r1           120      121     2.50        3\n"
            "hall  r\"2           10       10     0.25        1\n"
            "\n"
            "rejects by reason:\n"
            "ROBOT  REASON                  COUNT\n"
            "-----  ----------------------  -----\n"
            "r1     non_finite_pose             3\n"
            "r\"2    keyframe_id_regression      1\n");
}

TEST(StatusCommand, WhatTheDaemonLeftOutOfItsReplyIsSaid) {
  core::MapQueryReply reply = TwoMapsReply();
  reply.robot_count = 1100;
  reply.reject_pair_count = 5000;
  const std::string text = PrintedReply(*CreateStatusCommand(), reply, {});
  EXPECT_NE(text.find("(the daemon listed the 2 most recently seen of its 1100 robots)"), std::string::npos) << text;
  EXPECT_NE(text.find("(the daemon listed the 2 largest of its 5000 reject counts)"), std::string::npos) << text;
  EXPECT_EQ(PrintedReply(*CreateStatusCommand(), TwoMapsReply(), {}).find("the daemon listed"), std::string::npos);
  const std::string json = PrintedReply(*CreateStatusCommand(), reply, {"--map", "hall", "--json"});
  EXPECT_NE(json.find(R"("robot_count":1100,"reject_pair_count":5000)"), std::string::npos) << json;
}

TEST(StatusCommand, EmptyServiceSaysSoInsteadOfEmptyTables) {
  core::MapQueryReply reply;
  EXPECT_EQ(PrintedReply(*CreateStatusCommand(), reply, {}),
            "uptime 0s, keyframes accepted 0, rejects 0\n"
            "memory 0.0 MiB resident, 0 samples waiting for keyframes (0.0 MiB), 0 queued for "
            "mapping\n\nrobots: none yet\n\n"
            "rejects by reason: none\n");
  EXPECT_EQ(PrintedReply(*CreateStatusCommand(), reply, {"--json"}),
            R"({"uptime_s":0,"keyframes_total":0,"rejects_total":0,"robot_count":0,"reject_pair_count":0,"service_time_ns":0,)"
            R"("resident_bytes":0,"pending_samples":0,"pending_bytes":0,"mapping_queue":0,)"
            R"("robots":[],"reject_counts":[],"undecodable_total":0,"undecodable":[]})"
            "\n");
}

}  // namespace
}  // namespace placegraph::cli
