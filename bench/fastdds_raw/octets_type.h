// A plain octet-sequence topic type for Fast DDS, written by hand (no IDL, no generated code): the
// raw throughput floor sends samples of the product's sizes without the product's types.
#ifndef PLACEGRAPH_BENCH_FASTDDS_RAW_OCTETS_TYPE_H_
#define PLACEGRAPH_BENCH_FASTDDS_RAW_OCTETS_TYPE_H_

#include <cstdint>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>

namespace placegraph::bench::fastdds_raw {

// One sample: its publisher, its sequence number, and `bytes` of payload.
struct Octets {
  uint32_t publisher = 0;
  uint32_t sequence = 0;
  std::vector<uint8_t> bytes;
};

// CDR little endian: encapsulation header, the two counters, the sequence length, the bytes.
class OctetsType final : public eprosima::fastdds::dds::TopicDataType {
 public:
  explicit OctetsType(uint32_t max_bytes);
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override { return new Octets(); }
  void deleteData(void* data) override { delete static_cast<Octets*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace placegraph::bench::fastdds_raw

#endif  // PLACEGRAPH_BENCH_FASTDDS_RAW_OCTETS_TYPE_H_
