// SendOverboundFromCyclone: raw Cyclone C API with the unbounded twin types.
#include <dds/dds.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "service/transport/cyclonedds/loopback_guard.h"
#include "service/transport/testing/overbound_writers.h"
#include "service/transport/transport_interface.h"
#include "unbounded_placegraph.h"

namespace placegraph::transport::testing {
namespace {

constexpr dds_duration_t kWait = DDS_SECS(15);

Status Failed(const std::string& what, dds_return_t code) {
  return Unavailable("overbound Cyclone peer: " + what + ": " + dds_strretcode(code));
}

// A writer on `topic_name` that has matched the daemon's reader.
Result<dds_entity_t> MatchedWriter(dds_entity_t participant, const dds_topic_descriptor_t* type,
                                   const std::string& topic_name, dds_durability_kind_t durability) {
  const dds_entity_t topic = dds_create_topic(participant, type, topic_name.c_str(), nullptr, nullptr);
  if (topic < 0) return Failed("topic " + topic_name, topic);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(5));
  dds_qset_durability(qos, durability);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, 100, 100, 1, 100);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  if (writer < 0) return Failed("writer " + topic_name, writer);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  dds_publication_matched_status_t matched{};
  while (dds_get_publication_matched_status(writer, &matched) == DDS_RETCODE_OK &&
         matched.current_count == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      return Unavailable("overbound Cyclone peer: no reader matched " + topic_name);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return writer;
}

placegraph_msg_Keyframe Keyframe(const OverboundOptions& options, uint64_t id,
                                 std::string& map_id, std::vector<uint64_t>& landmarks) {
  placegraph_msg_Keyframe keyframe{};
  keyframe.map_id = map_id.data();
  keyframe.robot_id = const_cast<char*>(options.robot_id.c_str());
  keyframe.keyframe_id = id;
  keyframe.pose.qw = 1.0;
  keyframe.landmark_ids._buffer = landmarks.data();
  keyframe.landmark_ids._length = keyframe.landmark_ids._maximum =
      static_cast<uint32_t>(landmarks.size());
  return keyframe;
}

}  // namespace

Status SendOverboundFromCyclone(const OverboundOptions& options) {
  if (Status guard = cyclonedds::CheckLoopbackOnly(std::getenv("CYCLONEDDS_URI"), options.domain_id);
      !guard.ok()) {
    return guard;
  }
  const dds_entity_t participant = dds_create_participant(
      static_cast<dds_domainid_t>(options.domain_id), nullptr, nullptr);
  if (participant < 0) return Failed("participant", participant);
  auto run = [&]() -> Status {
    Result<dds_entity_t> keyframes = MatchedWriter(participant, &placegraph_msg_Keyframe_desc,
                                                   TopicName(Topic::kKeyframes),
                                                   DDS_DURABILITY_TRANSIENT_LOCAL);
    if (!keyframes.ok()) return keyframes.status();
    Result<dds_entity_t> detections =
        MatchedWriter(participant, &placegraph_msg_DetectionSet_desc,
                      TopicName(Topic::kDetections), DDS_DURABILITY_TRANSIENT_LOCAL);
    if (!detections.ok()) return detections.status();
    Result<dds_entity_t> requests =
        MatchedWriter(participant, &placegraph_msg_MapQueryRequest_desc,
                      ServiceRequestTopicName(Service::kMapQuery), DDS_DURABILITY_VOLATILE);
    if (!requests.ok()) return requests.status();

    std::string map_id = options.map_id;
    std::string long_map_id = options.map_id + std::string(100, 'm');
    std::vector<uint64_t> few(10, 7), many(150000, 7), huge(1500000, 7);
    const placegraph_msg_Keyframe bad_keyframes[] = {
        Keyframe(options, 1, long_map_id, few), Keyframe(options, 2, map_id, many),
        Keyframe(options, 3, map_id, huge)};
    for (const placegraph_msg_Keyframe& keyframe : bad_keyframes) {
      if (dds_return_t rc = dds_write(*keyframes, &keyframe); rc != DDS_RETCODE_OK) {
        return Failed("write of an over-bound keyframe", rc);
      }
    }
    std::vector<placegraph_msg_Detection> many_detections(5000);
    for (auto& detection : many_detections) detection.confidence = 0.5f;
    placegraph_msg_DetectionSet detection_set{};
    detection_set.map_id = map_id.data();
    detection_set.robot_id = const_cast<char*>(options.robot_id.c_str());
    detection_set.keyframe_id = 2;
    detection_set.detections._buffer = many_detections.data();
    detection_set.detections._length = detection_set.detections._maximum = 5000;
    if (dds_return_t rc = dds_write(*detections, &detection_set); rc != DDS_RETCODE_OK) {
      return Failed("write of an over-bound detection set", rc);
    }
    std::string long_client_id(1000, 'c');
    placegraph_msg_MapQueryRequest request{};
    request.header.client_id = long_client_id.data();
    request.map_id = map_id.data();
    request.robot_id = const_cast<char*>(options.robot_id.c_str());
    if (dds_return_t rc = dds_write(*requests, &request); rc != DDS_RETCODE_OK) {
      return Failed("write of an over-bound request", rc);
    }
    const placegraph_msg_Keyframe valid =
        Keyframe(options, options.valid_keyframe_id, map_id, few);
    if (dds_return_t rc = dds_write(*keyframes, &valid); rc != DDS_RETCODE_OK) {
      return Failed("write of the valid keyframe", rc);
    }
    for (dds_entity_t writer : {*keyframes, *detections, *requests}) {
      if (dds_return_t rc = dds_wait_for_acks(writer, kWait); rc != DDS_RETCODE_OK) {
        return Failed("waiting for the daemon to acknowledge every sample", rc);
      }
    }
    return Status::Ok();
  };
  Status status = run();
  dds_delete(participant);
  return status;
}

}  // namespace placegraph::transport::testing
