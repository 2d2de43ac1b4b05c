// What the Fast DDS adapter's readers take: the fastddsgen value together with what the generated
// code cannot tell, namely the robot ids' bytes as sent (fastddsgen's fixed_string<64> cuts a
// string at its bound and at a NUL, and reads one without its closing NUL) and whether the CDR
// decoded at all (Fast DDS drops what its generated code refuses, saying nothing). Writers send
// the same type. Used by participant.cc only.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_RECEIVED_SAMPLE_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_RECEIVED_SAMPLE_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>

#include "service/transport/fastdds/wire_types.h"

namespace placegraph::transport::fastdds {

template <typename Core>
struct Received {
  WireOf<Core> wire;
  std::vector<std::string> ids;  // the id fields IdFieldsOf<Core> lists, as sent (no NUL added)
  std::string fault;             // not empty: the sample could not be decoded, and why
};

// The leading fields of the robot topics that are ids: map_id, robot_id and, for a loop closure,
// after its keyframe_id, matched_robot_id. 0 for every other type.
enum class IdLayout { kNone, kMapAndRobot, kLoopClosure };
template <typename Core>
inline constexpr IdLayout kIdLayout = IdLayout::kNone;
template <>
inline constexpr IdLayout kIdLayout<core::Keyframe> = IdLayout::kMapAndRobot;
template <>
inline constexpr IdLayout kIdLayout<core::DetectionSet> = IdLayout::kMapAndRobot;
template <>
inline constexpr IdLayout kIdLayout<core::Scan> = IdLayout::kMapAndRobot;
template <>
inline constexpr IdLayout kIdLayout<core::LoopClosure> = IdLayout::kLoopClosure;
template <>
inline constexpr IdLayout kIdLayout<core::EdgeStateReport> = IdLayout::kMapAndRobot;
template <>
inline constexpr IdLayout kIdLayout<core::CategoryVector> = IdLayout::kMapAndRobot;

// Reads the id strings of `layout` from a serialized @final sample (4-byte encapsulation header,
// then plain CDR, either byte order). False with `fault` set when a string is empty (CDR strings
// hold at least their NUL), lacks its closing NUL, runs past the sample, or the encapsulation is
// not plain CDR.
bool ReadIdFields(const unsigned char* data, size_t size, IdLayout layout,
                  std::vector<std::string>* ids, std::string* fault);

// The fastddsgen PubSubType of `Core`, reading into and writing from Received<Core>.
template <typename Core>
class ReceivedPubSubType final : public eprosima::fastdds::dds::TopicDataType {
 public:
  using Payload = eprosima::fastrtps::rtps::SerializedPayload_t;

  ReceivedPubSubType() {
    setName(inner_.getName());
    m_typeSize = inner_.m_typeSize;
    m_isGetKeyDefined = inner_.m_isGetKeyDefined;
  }

  bool serialize(void* data, Payload* payload) override {
    return inner_.serialize(&static_cast<Received<Core>*>(data)->wire, payload);
  }

  // Always true: a sample that does not decode is delivered with `fault` set, so the reader learns
  // of it and of its writer (a false here makes Fast DDS drop it silently).
  bool deserialize(Payload* payload, void* data) override {
    auto* sample = static_cast<Received<Core>*>(data);
    sample->ids.clear();
    sample->fault.clear();
    if (kIdLayout<Core> != IdLayout::kNone &&
        !ReadIdFields(payload->data, payload->length, kIdLayout<Core>, &sample->ids,
                      &sample->fault)) {
      return true;
    }
    try {
      if (!inner_.deserialize(payload, &sample->wire)) sample->fault = "malformed CDR";
    } catch (...) {  // fastcdr's exceptions the generated code does not catch
      sample->fault = "malformed CDR";
    }
    return true;
  }

  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return inner_.getSerializedSizeProvider(&static_cast<Received<Core>*>(data)->wire);
  }
  void* createData() override { return new Received<Core>(); }
  void deleteData(void* data) override { delete static_cast<Received<Core>*>(data); }
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5) override {
    return inner_.getKey(&static_cast<Received<Core>*>(data)->wire, handle, force_md5);
  }

 private:
  typename WireType<Core>::PubSub inner_;
};

// Puts the ids as sent back into the converted core value (the generated copy may be cut).
void RestoreIds(const std::vector<std::string>& ids, core::Keyframe& out);
void RestoreIds(const std::vector<std::string>& ids, core::DetectionSet& out);
void RestoreIds(const std::vector<std::string>& ids, core::Scan& out);
void RestoreIds(const std::vector<std::string>& ids, core::LoopClosure& out);
void RestoreIds(const std::vector<std::string>& ids, core::EdgeStateReport& out);
void RestoreIds(const std::vector<std::string>& ids, core::CategoryVector& out);
template <typename Core>
void RestoreIds(const std::vector<std::string>&, Core&) {}

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_RECEIVED_SAMPLE_H_
