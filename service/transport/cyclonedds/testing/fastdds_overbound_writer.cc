// SendOverboundFromFastDds: the Fast DDS adapter's participant with the real fastddsgen types,
// whose std::vector sequences are not checked against the IDL's bounds on write.
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "service/transport/cyclonedds/testing/overbound_writers.h"
#include "service/transport/fastdds/endpoint_qos.h"
#include "service/transport/fastdds/participant.h"
#include "service/transport/fastdds/wire_types.h"

namespace placegraph::transport::cyclonedds::testing {
namespace {

namespace dds = eprosima::fastdds::dds;
using fastdds::QosClass;

template <typename Core>
Result<dds::DataWriter*> MatchedWriter(fastdds::Participant& participant, Topic topic) {
  Result<dds::DataWriter*> writer = participant.CreateWriter(
      TopicName(topic), fastdds::TypeSupportOf<Core>(), fastdds::WriterQos(QosClass::kIngest, 1000));
  if (!writer.ok()) return writer.status();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  dds::PublicationMatchedStatus matched;
  while ((*writer)->get_publication_matched_status(matched), matched.current_count == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      return Unavailable("overbound Fast DDS peer: no reader matched " + TopicName(topic));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return writer;
}

msg::Keyframe Keyframe(const OverboundOptions& options, uint64_t id, size_t landmarks) {
  msg::Keyframe keyframe;
  keyframe.map_id(options.map_id);
  keyframe.robot_id(options.robot_id);
  keyframe.keyframe_id(id);
  keyframe.pose().qw(1.0);
  keyframe.landmark_ids(std::vector<uint64_t>(landmarks, 7));
  return keyframe;
}

}  // namespace

Status SendOverboundFromFastDds(const OverboundOptions& options) {
  TransportOptions transport_options;
  transport_options.domain_id = options.domain_id;
  transport_options.require_loopback = true;
  transport_options.participant_name = "overbound-fastdds-peer";
  Result<std::unique_ptr<fastdds::Participant>> participant =
      fastdds::Participant::Create(transport_options);
  if (!participant.ok()) return participant.status();
  Result<dds::DataWriter*> keyframes = MatchedWriter<core::Keyframe>(**participant, Topic::kKeyframes);
  if (!keyframes.ok()) return keyframes.status();
  Result<dds::DataWriter*> scans = MatchedWriter<core::Scan>(**participant, Topic::kScans);
  if (!scans.ok()) return scans.status();

  msg::Keyframe many = Keyframe(options, 1, 150000);
  msg::Keyframe bad_enum = Keyframe(options, 2, 10);
  bad_enum.tracking(static_cast<msg::TrackingState>(7));
  msg::Scan wide;
  wide.map_id(options.map_id);
  wide.robot_id(options.robot_id);
  wide.scan_id(1);
  wide.pose().qw(1.0);
  wide.ranges_m(std::vector<float>(5000, 1.0f));
  msg::Keyframe valid = Keyframe(options, options.valid_keyframe_id, 10);
  if (!(*keyframes)->write(&many) || !(*keyframes)->write(&bad_enum) || !(*scans)->write(&wide) ||
      !(*keyframes)->write(&valid)) {
    return Unavailable("overbound Fast DDS peer: Fast DDS refused a write");
  }
  const eprosima::fastrtps::Duration_t wait(15, 0);
  for (dds::DataWriter* writer : {*keyframes, *scans}) {
    if (writer->wait_for_acknowledgments(wait) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return Timeout("overbound Fast DDS peer: the daemon did not acknowledge every sample");
    }
  }
  return Status::Ok();
}

}  // namespace placegraph::transport::cyclonedds::testing
