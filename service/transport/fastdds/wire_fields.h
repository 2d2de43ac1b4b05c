// Field-level pieces of the core <-> Fast DDS wire conversions: bounded strings and sequences,
// enums, poses and the reply status. Used only by the message conversions of this adapter.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_FIELDS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_FIELDS_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <fastrtps/utils/fixed_size_string.hpp>

#include "placegraph.h"
#include "service/core/pose.h"
#include "service/core/status.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::transport::fastdds {

// CheckString, CheckSequence, CheckEnum, the IDL's enum counts and PLACEGRAPH_WIRE_CHECK are the
// vendor-neutral ones of wire_bounds.h, shared with the Cyclone DDS adapter.
using idl::kEntityKindCount;
using idl::kErrorCodeCount;
using idl::kEventKindCount;
using idl::kJunctionTypeCount;
using idl::kMapQueryKindCount;
using idl::kNodeKindCount;
using idl::kSampleKindCount;
using idl::kTrackingStateCount;

// Checks `value` against string<N> and copies it; `out` is untouched on error.
template <size_t N>
Status CopyString(std::string_view field, const std::string& value,
                  eprosima::fastrtps::fixed_string<N>& out) {
  Status status = CheckString(field, value, N);
  if (status.ok()) out = value;
  return status;
}

template <size_t N>
std::string FromFixed(const eprosima::fastrtps::fixed_string<N>& value) {
  return std::string(value.c_str(), value.size());
}

void PoseToWire(const core::Pose& in, msg::Pose3D& out);
core::Pose PoseFromWire(const msg::Pose3D& in);

// Reply status: code to ReplyHeader.error, message to ReplyHeader.message, cut to the IDL's 256
// characters (a human-readable text is better cut than lost with the whole reply).
void StatusToWire(const Status& status, msg::ReplyHeader& out);
// An error code this build does not know becomes kInternal naming the code.
Status StatusFromWire(const msg::ReplyHeader& in);

// Converts each element with `convert(const In&, Out&) -> Status`; an element's error comes back
// prefixed with "<field>[i]: ". Bounds are checked by the caller (CheckSequence) beforehand.
template <typename In, typename Out, typename Convert>
Status ConvertSequence(std::string_view field, const std::vector<In>& in, std::vector<Out>& out,
                       Convert convert) {
  out.clear();
  out.resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    Status status = convert(in[i], out[i]);
    if (!status.ok()) {
      return Status(status.code(),
                    std::string(field) + "[" + std::to_string(i) + "]: " + status.message());
    }
  }
  return Status::Ok();
}

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_FIELDS_H_
