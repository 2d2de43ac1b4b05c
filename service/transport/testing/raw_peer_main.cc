// placegraph-raw-peer --domain N [--map M] [--robot R] [--cut-robot ID]: writes raw CDR to a
// running placegraphd through Cyclone's C API with raw_placegraph.idl's twin types, then exits 0
// once the daemon acknowledged every sample at the DDS level. As robot R, on one keyframe writer:
//   1  a valid keyframe (the writer announces R)
//   2  robot id --cut-robot + "Z" (one byte over 64 when --cut-robot has 64)
//   3  map id M + NUL + "evil"
//   4  robot id R without its closing NUL
//   5  tracking state 7
//   6  a robot id string of length 0 (not even its NUL)
//   7  a valid keyframe
// and on a detections writer that never sends a decodable sample, one truncated detection set.
// Test tool of tests/integration/bad_input_corpus_test.cc.
#include <dds/dds.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "raw_placegraph.h"
#include "service/options/flags.h"
#include "service/transport/cyclonedds/loopback_guard.h"
#include "service/transport/transport_interface.h"

namespace {

using placegraph::Result;
using placegraph::Status;

Status Failed(const std::string& what, dds_return_t code) {
  return placegraph::Unavailable("raw peer: " + what + ": " + dds_strretcode(code));
}

Result<dds_entity_t> MatchedWriter(dds_entity_t participant, const dds_topic_descriptor_t* type,
                                   const std::string& topic_name) {
  const dds_entity_t topic = dds_create_topic(participant, type, topic_name.c_str(), nullptr, nullptr);
  if (topic < 0) return Failed("topic " + topic_name, topic);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(5));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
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
      return placegraph::Unavailable("raw peer: no reader matched " + topic_name);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return writer;
}

// The CDR bytes of a string: its text and the closing NUL.
std::vector<uint8_t> CdrString(const std::string& text) {
  std::vector<uint8_t> bytes(text.begin(), text.end());
  bytes.push_back(0);
  return bytes;
}

template <typename Seq>
void Point(std::vector<uint8_t>& bytes, Seq& out) {
  out._buffer = bytes.data();
  out._length = out._maximum = static_cast<uint32_t>(bytes.size());
  out._release = false;
}

struct RawKeyframe {
  std::vector<uint8_t> map_id, robot_id;
  uint64_t keyframe_id = 0;
  uint32_t tracking = 0;
  std::vector<uint64_t> landmarks{1, 2, 3};
};

Status Write(dds_entity_t writer, RawKeyframe& k) {
  placegraph_msg_Keyframe sample{};
  Point(k.map_id, sample.map_id);
  Point(k.robot_id, sample.robot_id);
  sample.keyframe_id = k.keyframe_id;
  sample.stamp_ns = static_cast<int64_t>(k.keyframe_id) * 500'000'000;
  sample.pose.x = 0.5 * static_cast<double>(k.keyframe_id);
  sample.pose.qw = 1.0;
  sample.tracking = k.tracking;
  sample.landmark_ids._buffer = k.landmarks.data();
  sample.landmark_ids._length = sample.landmark_ids._maximum = static_cast<uint32_t>(k.landmarks.size());
  if (dds_return_t rc = dds_write(writer, &sample); rc != DDS_RETCODE_OK) {
    return Failed("write of keyframe " + std::to_string(k.keyframe_id), rc);
  }
  return Status::Ok();
}

Status Run(int domain, const std::string& map, const std::string& robot, const std::string& cut_robot) {
  const dds_entity_t participant = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  if (participant < 0) return Failed("participant", participant);
  auto run = [&]() -> Status {
    using placegraph::transport::Topic;
    Result<dds_entity_t> keyframes = MatchedWriter(participant, &placegraph_msg_Keyframe_desc,
                                                   placegraph::transport::TopicName(Topic::kKeyframes));
    if (!keyframes.ok()) return keyframes.status();
    Result<dds_entity_t> detections = MatchedWriter(participant, &placegraph_msg_DetectionSet_desc,
                                                    placegraph::transport::TopicName(Topic::kDetections));
    if (!detections.ok()) return detections.status();
    const auto valid = [&](uint64_t id) { return RawKeyframe{CdrString(map), CdrString(robot), id}; };
    std::vector<RawKeyframe> samples;
    samples.push_back(valid(1));
    samples.push_back(valid(2));
    samples.back().robot_id = CdrString(cut_robot + "Z");
    samples.push_back(valid(3));
    samples.back().map_id = CdrString(map + std::string(1, '\0') + "evil");
    samples.push_back(valid(4));
    samples.back().robot_id.pop_back();  // no closing NUL
    samples.push_back(valid(5));
    samples.back().tracking = 7;
    samples.push_back(valid(6));
    samples.back().robot_id.clear();
    samples.push_back(valid(7));
    for (RawKeyframe& k : samples) {
      if (Status s = Write(*keyframes, k); !s.ok()) return s;
      if (k.keyframe_id == 1) {
        // The daemon learns which robot this writer is from keyframe 1: let it take that one
        // before the samples it cannot decode (Cyclone reports those as they arrive).
        if (dds_return_t rc = dds_wait_for_acks(*keyframes, DDS_SECS(15)); rc != DDS_RETCODE_OK) {
          return Failed("waiting for keyframe 1 to be acknowledged", rc);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
      }
    }
    std::vector<uint8_t> map_bytes = CdrString(map), robot_bytes = CdrString(robot);
    placegraph_msg_DetectionSet cut{};
    Point(map_bytes, cut.map_id);
    Point(robot_bytes, cut.robot_id);
    cut.keyframe_id = 1;
    if (dds_return_t rc = dds_write(*detections, &cut); rc != DDS_RETCODE_OK) {
      return Failed("write of the truncated detection set", rc);
    }
    for (dds_entity_t writer : {*keyframes, *detections}) {
      if (dds_return_t rc = dds_wait_for_acks(writer, DDS_SECS(15)); rc != DDS_RETCODE_OK) {
        return Failed("waiting for the daemon to acknowledge every sample", rc);
      }
    }
    return Status::Ok();
  };
  Status status = run();
  dds_delete(participant);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace placegraph;
  options::Flags flags;
  flags.DefineInt("domain", 0, 0, 232, "N", "DDS domain of placegraphd");
  flags.DefineString("map", "floor-1", "M", "an existing map");
  flags.DefineString("robot", "raw-peer", "R", "robot id of the samples");
  flags.DefineString("cut-robot", std::string(64, 'A'), "ID", "a robot id the 65-byte one must not become");
  if (Status s = flags.Parse(std::vector<std::string>(argv + 1, argv + argc)); !s.ok()) {
    std::fprintf(stderr, "%s\n%s", s.message().c_str(), flags.Describe().c_str());
    return 2;
  }
  const int domain = static_cast<int>(flags.GetInt("domain"));
  if (Status guard = transport::cyclonedds::CheckLoopbackOnly(std::getenv("CYCLONEDDS_URI"), domain);
      !guard.ok()) {
    std::fprintf(stderr, "placegraph-raw-peer: %s\n", guard.ToString().c_str());
    return 1;
  }
  const Status sent = Run(domain, flags.GetString("map"), flags.GetString("robot"), flags.GetString("cut-robot"));
  if (!sent.ok()) {
    std::fprintf(stderr, "placegraph-raw-peer: %s\n", sent.ToString().c_str());
    return 1;
  }
  return 0;
}
