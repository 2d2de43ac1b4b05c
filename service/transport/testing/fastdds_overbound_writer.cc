// SendOverboundFromFastDds: the Fast DDS adapter's participant, whose writers copy fields without
// checking them: sequences of any length go out (Fast DDS checks no bound on write).
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "service/transport/vendor_adapters.h"
#include "service/transport/testing/overbound_writers.h"

namespace placegraph::transport::testing {
namespace {

Result<std::unique_ptr<WriterInterface>> MatchedWriter(ParticipantInterface& participant,
                                                       Topic topic) {
  Result<std::unique_ptr<WriterInterface>> writer = participant.CreateWriter(
      {TopicName(topic), WireIndexOf(topic), QosOf(QosClass::kIngest, 1000)});
  if (!writer.ok()) return writer.status();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while ((*writer)->MatchedReaders() == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      return Unavailable("overbound Fast DDS peer: no reader matched " + TopicName(topic));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return writer;
}

core::Keyframe Keyframe(const OverboundOptions& options, uint64_t id, size_t landmarks) {
  core::Keyframe keyframe;
  keyframe.map_id = options.map_id;
  keyframe.robot_id = options.robot_id;
  keyframe.keyframe_id = id;
  keyframe.landmark_ids.assign(landmarks, 7);
  return keyframe;
}

}  // namespace

Status SendOverboundFromFastDds(const OverboundOptions& options) {
  TransportOptions transport_options;
  transport_options.domain_id = options.domain_id;
  transport_options.require_loopback = true;
  transport_options.participant_name = "overbound-fastdds-peer";
  Result<std::unique_ptr<ParticipantInterface>> participant =
      fastdds::CreateParticipant(transport_options);
  if (!participant.ok()) return participant.status();
  Result<std::unique_ptr<WriterInterface>> keyframes =
      MatchedWriter(**participant, Topic::kKeyframes);
  if (!keyframes.ok()) return keyframes.status();
  Result<std::unique_ptr<WriterInterface>> scans = MatchedWriter(**participant, Topic::kScans);
  if (!scans.ok()) return scans.status();

  const core::Keyframe many = Keyframe(options, 1, 150000);
  core::Keyframe bad_enum = Keyframe(options, 2, 10);
  bad_enum.tracking = static_cast<core::TrackingState>(7);
  core::Scan wide;
  wide.map_id = options.map_id;
  wide.robot_id = options.robot_id;
  wide.scan_id = 1;
  wide.ranges_m.assign(5000, 1.0f);
  const core::Keyframe valid = Keyframe(options, options.valid_keyframe_id, 10);
  const std::vector<std::pair<WriterInterface*, WireMessageRef>> writes = {
      {keyframes->get(), &many}, {keyframes->get(), &bad_enum}, {scans->get(), &wide},
      {keyframes->get(), &valid}};
  for (const auto& [writer, sample] : writes) {
    if (Status written = writer->Write(sample, {}); !written.ok()) return written;
  }
  for (WriterInterface* writer : {keyframes->get(), scans->get()}) {
    Result<bool> acknowledged = writer->WaitForAcknowledgments(std::chrono::seconds(15));
    if (!acknowledged.ok()) return acknowledged.status();
    if (!*acknowledged) {
      return Timeout("overbound Fast DDS peer: the daemon did not acknowledge every sample");
    }
  }
  return Status::Ok();
}

}  // namespace placegraph::transport::testing
