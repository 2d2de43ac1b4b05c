#include "bench/fastdds_raw/octets_type.h"

#include <cstring>

namespace placegraph::bench::fastdds_raw {
namespace {

constexpr uint32_t kHeaderBytes = 4 + 3 * 4;  // encapsulation, publisher, sequence, length

uint32_t SizeOf(const Octets& sample) { return kHeaderBytes + static_cast<uint32_t>(sample.bytes.size()); }

}  // namespace

OctetsType::OctetsType(uint32_t max_bytes) {
  setName("placegraph::bench::Octets");
  m_typeSize = kHeaderBytes + max_bytes;
  m_isGetKeyDefined = false;
}

bool OctetsType::serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto& sample = *static_cast<const Octets*>(data);
  const uint32_t size = SizeOf(sample);
  if (size > payload->max_size) return false;
  const uint32_t length = static_cast<uint32_t>(sample.bytes.size());
  const uint8_t header[4] = {0x00, 0x01, 0x00, 0x00};  // CDR_LE
  uint8_t* out = payload->data;
  std::memcpy(out, header, 4);
  std::memcpy(out + 4, &sample.publisher, 4);
  std::memcpy(out + 8, &sample.sequence, 4);
  std::memcpy(out + 12, &length, 4);
  if (length > 0) std::memcpy(out + kHeaderBytes, sample.bytes.data(), length);
  payload->length = size;
  payload->encapsulation = CDR_LE;
  return true;
}

bool OctetsType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) {
  auto& sample = *static_cast<Octets*>(data);
  if (payload->length < kHeaderBytes) return false;
  uint32_t length = 0;
  std::memcpy(&sample.publisher, payload->data + 4, 4);
  std::memcpy(&sample.sequence, payload->data + 8, 4);
  std::memcpy(&length, payload->data + 12, 4);
  if (length > payload->length - kHeaderBytes) return false;
  sample.bytes.assign(payload->data + kHeaderBytes, payload->data + kHeaderBytes + length);
  return true;
}

std::function<uint32_t()> OctetsType::getSerializedSizeProvider(void* data) {
  return [data] { return SizeOf(*static_cast<const Octets*>(data)); };
}

}  // namespace placegraph::bench::fastdds_raw
