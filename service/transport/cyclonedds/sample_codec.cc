#include "service/transport/cyclonedds/sample_codec.h"

#include <cstring>
#include <memory>
#include <vector>

#include <dds/ddsi/ddsi_cdrstream.h>

#include "service/transport/cyclonedds/conversions.h"

namespace placegraph::transport::cyclonedds {
namespace {

constexpr size_t kHeaderBytes = 4;  // encapsulation identifier (big-endian) and options

struct Encapsulation {
  uint32_t xcdr_version = 0;
  bool little_endian = false;
};

// The plain encodings a @final type may arrive in; Cyclone refuses the rest.
bool ReadEncapsulation(std::string_view bytes, Encapsulation* out) {
  if (bytes.size() < kHeaderBytes || bytes[0] != 0) return false;
  switch (static_cast<unsigned char>(bytes[1])) {
    case 0x00: *out = {1, false}; return true;  // CDR_BE
    case 0x01: *out = {1, true}; return true;   // CDR_LE
    case 0x06: *out = {2, false}; return true;  // CDR2_BE
    case 0x07: *out = {2, true}; return true;   // CDR2_LE
    default: return false;
  }
}

struct SampleDeleter {
  const dds_topic_descriptor_t* type;
  void operator()(void* sample) const { dds_sample_free(sample, type, DDS_FREE_ALL); }
};

}  // namespace

Result<WireMessage> DecodeSample(size_t wire_index, std::string_view bytes) {
  return ForWireType(wire_index, [&](auto type) -> Result<WireMessage> {
    using Core = typename decltype(type)::type;
    Encapsulation encapsulation;
    if (!ReadEncapsulation(bytes, &encapsulation)) return InvalidArgument("not plain CDR");
    // Cyclone normalizes in place, and reads words at their alignment: an aligned copy.
    const uint32_t size = static_cast<uint32_t>(bytes.size() - kHeaderBytes);
    std::vector<uint64_t> words(size / 8 + 1);
    char* data = reinterpret_cast<char*>(words.data());
    std::memcpy(data, bytes.data() + kHeaderBytes, size);
    const dds_topic_descriptor_t* descriptor = DescriptorOf<Core>();
    const bool byte_swap = encapsulation.little_endian != (DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN);
    uint32_t end = 0;
    if (dds_stream_normalize_data(data, &end, size, byte_swap, encapsulation.xcdr_version,
                                  descriptor->m_ops) == nullptr) {
      return InvalidArgument("malformed CDR");
    }
    std::unique_ptr<void, SampleDeleter> sample(dds_alloc(descriptor->m_size),
                                                SampleDeleter{descriptor});
    dds_istream_t stream;
    dds_istream_init(&stream, end, data, encapsulation.xcdr_version);
    dds_stream_read(&stream, static_cast<char*>(sample.get()), descriptor->m_ops);
    Core core;
    CopyFromWire(*static_cast<const WireOf<Core>*>(sample.get()), core);
    return WireMessage(std::in_place_type<Core>, std::move(core));
  });
}

std::string EncodeSample(const WireMessage& message) {
  return std::visit(
      [](const auto& core) {
        using Core = std::decay_t<decltype(core)>;
        WireOf<Core> wire{};
        WireBuffers buffers;
        CopyToWire(core, Correlation{}, wire, buffers);
        dds_ostream_t stream;
        dds_ostream_init(&stream, 0, 1);
        dds_stream_write(&stream, reinterpret_cast<const char*>(&wire), DescriptorOf<Core>()->m_ops);
        const char header[kHeaderBytes] = {0, DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN ? 1 : 0, 0, 0};
        std::string bytes(header, kHeaderBytes);
        bytes.append(reinterpret_cast<const char*>(stream.m_buffer), stream.m_index);
        dds_ostream_fini(&stream);
        return bytes;
      },
      message);
}

}  // namespace placegraph::transport::cyclonedds
