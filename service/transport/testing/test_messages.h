// Fully populated core messages and field-by-field comparisons for the transport tests (the
// conformance suite over both vendors). Test code only.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_TESTING_TEST_MESSAGES_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_TESTING_TEST_MESSAGES_H_

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"

namespace placegraph::transport::testing {

// Every field set to a distinct, non-default value; `landmarks` ids with 32 descriptor bytes each.
inline core::Keyframe MakeKeyframe(uint64_t keyframe_id, size_t landmarks) {
  core::Keyframe keyframe;
  keyframe.map_id = "floor-3";
  keyframe.robot_id = "robot-a";
  keyframe.keyframe_id = keyframe_id;
  keyframe.stamp_ns = 1'700'000'000'123'456'789;
  keyframe.pose.translation = {1.25, -3.5, 0.125};
  keyframe.pose.rotation = Eigen::Quaterniond(0.9238795325112867, 0.0, 0.0, 0.3826834323650898);
  keyframe.tracking = core::TrackingState::kRelocalized;
  for (size_t i = 0; i < landmarks; ++i) {
    keyframe.landmark_ids.push_back(1'000'000'000'000ull + i * 7);
    for (size_t b = 0; b < core::kDescriptorBytes; ++b) {
      keyframe.descriptors.push_back(static_cast<uint8_t>((i * 31 + b) & 0xFF));
    }
  }
  return keyframe;
}

inline void ExpectSamePose(const core::Pose& a, const core::Pose& b) {
  EXPECT_EQ(a.translation, b.translation);
  EXPECT_EQ(a.rotation.coeffs(), b.rotation.coeffs());
}

inline void ExpectSameKeyframe(const core::Keyframe& a, const core::Keyframe& b) {
  EXPECT_EQ(a.map_id, b.map_id);
  EXPECT_EQ(a.robot_id, b.robot_id);
  EXPECT_EQ(a.keyframe_id, b.keyframe_id);
  EXPECT_EQ(a.stamp_ns, b.stamp_ns);
  ExpectSamePose(a.pose, b.pose);
  EXPECT_EQ(a.tracking, b.tracking);
  EXPECT_EQ(a.landmark_ids, b.landmark_ids);
  EXPECT_EQ(a.descriptors, b.descriptors);
}

// A map_query reply of about `places` * 3 KB: every place carries 32 robot ids, 80 object
// counts and 64 neighbours (the IDL's maxima), so 300 places make roughly 1 MB on the wire.
inline core::MapQueryReply MakeMapQueryReply(size_t places) {
  core::MapQueryReply reply;
  reply.service_time_ns = 42;
  reply.uptime_s = 12.5;
  reply.keyframes_total = 9000;
  reply.rejects_total = 3;
  reply.robot_count = 1100;  // more than listed, as a status of a big fleet
  reply.reject_pair_count = 5000;
  reply.robots.push_back({"floor-3", "robot-a", 10, 99, 1, 2.5, 77});
  reply.reject_counts.push_back({"robot-a", core::RejectReason::kBadQuaternion, 4});
  reply.maps.push_back({"floor-3", 5, 6, 7, 8, 9, 10});
  core::KeyframeInfo keyframe;
  keyframe.robot_id = "robot-a";
  keyframe.keyframe_id = 99;
  keyframe.stamp_ns = -5;
  keyframe.pose = core::Pose::Planar(1, 2, 0.5);
  keyframe.tracking = core::TrackingState::kLost;
  keyframe.place_id = 4;
  keyframe.landmarks = 300;
  keyframe.detections = 7;
  reply.keyframes.push_back(keyframe);
  for (size_t p = 0; p < places; ++p) {
    core::PlaceInfo place;
    place.place_id = p + 1;
    place.category = "corridor";
    place.keyframes = static_cast<uint32_t>(p);
    place.centroid_x = 0.5 * p;
    place.centroid_y = 0.25 * p;
    place.min_x = -2.0 * p;
    place.min_y = -3.0 * p;
    place.max_x = 4.0 * p;
    place.max_y = -1.0 * p;
    place.merged_into_id = p % 3;
    for (uint16_t c = 0; c < 80; ++c) {
      const auto n = static_cast<uint32_t>(p);
      place.objects.push_back({c, c * 3u + n, c * 5u + n + 1});
    }
    for (uint64_t n = 0; n < 64; ++n) place.neighbours.push_back(p * 100 + n);
    for (int r = 0; r < 32; ++r) {
      place.robots.push_back("robot-with-a-rather-long-name-" + std::to_string(r));
    }
    place.neighbour_count = 70 + static_cast<uint32_t>(p);  // more than listed, as a hub's
    place.robot_count = 40;
    place.category_vectors = 37 + static_cast<uint32_t>(p);
    place.category_probability = 0.875f;
    reply.places.push_back(place);
  }
  return reply;
}

inline void ExpectSameMapQueryReply(const core::MapQueryReply& a, const core::MapQueryReply& b) {
  EXPECT_EQ(a.status.code(), b.status.code());
  EXPECT_EQ(a.status.message(), b.status.message());
  EXPECT_EQ(a.service_time_ns, b.service_time_ns);
  EXPECT_EQ(a.uptime_s, b.uptime_s);
  EXPECT_EQ(a.keyframes_total, b.keyframes_total);
  EXPECT_EQ(a.rejects_total, b.rejects_total);
  EXPECT_EQ(a.robot_count, b.robot_count);
  EXPECT_EQ(a.reject_pair_count, b.reject_pair_count);
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].map_id, b.robots[i].map_id);
    EXPECT_EQ(a.robots[i].robot_id, b.robots[i].robot_id);
    EXPECT_EQ(a.robots[i].keyframes_stored, b.robots[i].keyframes_stored);
    EXPECT_EQ(a.robots[i].last_keyframe_id, b.robots[i].last_keyframe_id);
    EXPECT_EQ(a.robots[i].rejects, b.robots[i].rejects);
    EXPECT_EQ(a.robots[i].ingest_rate_hz, b.robots[i].ingest_rate_hz);
    EXPECT_EQ(a.robots[i].last_seen_ns, b.robots[i].last_seen_ns);
  }
  ASSERT_EQ(a.reject_counts.size(), b.reject_counts.size());
  for (size_t i = 0; i < a.reject_counts.size(); ++i) {
    EXPECT_EQ(a.reject_counts[i].robot_id, b.reject_counts[i].robot_id);
    EXPECT_EQ(a.reject_counts[i].reason, b.reject_counts[i].reason);
    EXPECT_EQ(a.reject_counts[i].count, b.reject_counts[i].count);
  }
  ASSERT_EQ(a.maps.size(), b.maps.size());
  for (size_t i = 0; i < a.maps.size(); ++i) {
    EXPECT_EQ(a.maps[i].map_id, b.maps[i].map_id);
    EXPECT_EQ(a.maps[i].created_ns, b.maps[i].created_ns);
    EXPECT_EQ(a.maps[i].keyframes, b.maps[i].keyframes);
    EXPECT_EQ(a.maps[i].robots, b.maps[i].robots);
    EXPECT_EQ(a.maps[i].places, b.maps[i].places);
    EXPECT_EQ(a.maps[i].junctions, b.maps[i].junctions);
    EXPECT_EQ(a.maps[i].edges, b.maps[i].edges);
  }
  ASSERT_EQ(a.keyframes.size(), b.keyframes.size());
  for (size_t i = 0; i < a.keyframes.size(); ++i) {
    EXPECT_EQ(a.keyframes[i].robot_id, b.keyframes[i].robot_id);
    EXPECT_EQ(a.keyframes[i].keyframe_id, b.keyframes[i].keyframe_id);
    EXPECT_EQ(a.keyframes[i].stamp_ns, b.keyframes[i].stamp_ns);
    ExpectSamePose(a.keyframes[i].pose, b.keyframes[i].pose);
    EXPECT_EQ(a.keyframes[i].tracking, b.keyframes[i].tracking);
    EXPECT_EQ(a.keyframes[i].place_id, b.keyframes[i].place_id);
    EXPECT_EQ(a.keyframes[i].landmarks, b.keyframes[i].landmarks);
    EXPECT_EQ(a.keyframes[i].detections, b.keyframes[i].detections);
  }
  ASSERT_EQ(a.places.size(), b.places.size());
  for (size_t i = 0; i < a.places.size(); ++i) {
    EXPECT_EQ(a.places[i].place_id, b.places[i].place_id);
    EXPECT_EQ(a.places[i].category, b.places[i].category);
    EXPECT_EQ(a.places[i].keyframes, b.places[i].keyframes);
    EXPECT_EQ(a.places[i].centroid_x, b.places[i].centroid_x);
    EXPECT_EQ(a.places[i].centroid_y, b.places[i].centroid_y);
    EXPECT_EQ(a.places[i].min_x, b.places[i].min_x);
    EXPECT_EQ(a.places[i].min_y, b.places[i].min_y);
    EXPECT_EQ(a.places[i].max_x, b.places[i].max_x);
    EXPECT_EQ(a.places[i].max_y, b.places[i].max_y);
    EXPECT_EQ(a.places[i].merged_into_id, b.places[i].merged_into_id);
    EXPECT_EQ(a.places[i].objects, b.places[i].objects);
    EXPECT_EQ(a.places[i].neighbours, b.places[i].neighbours);
    EXPECT_EQ(a.places[i].robots, b.places[i].robots);
    EXPECT_EQ(a.places[i].neighbour_count, b.places[i].neighbour_count);
    EXPECT_EQ(a.places[i].robot_count, b.places[i].robot_count);
    EXPECT_EQ(a.places[i].category_vectors, b.places[i].category_vectors);
    EXPECT_EQ(a.places[i].category_probability, b.places[i].category_probability);
  }
}

}  // namespace placegraph::transport::testing

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_TESTING_TEST_MESSAGES_H_
