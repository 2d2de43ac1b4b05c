// One Fast DDS participant of the raw floor with its two octet topics ("raw/keyframes",
// "raw/detections"), configured from RawSettings on top of the loaded XML profile (the loopback
// one: its UDP transport keeps its 127.0.0.1 whitelist, only its buffer sizes change).
#ifndef PLACEGRAPH_BENCH_FASTDDS_RAW_RAW_PARTICIPANT_H_
#define PLACEGRAPH_BENCH_FASTDDS_RAW_RAW_PARTICIPANT_H_

#include <array>
#include <functional>
#include <memory>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "bench/fastdds_raw/octets_type.h"
#include "bench/fastdds_raw/raw_settings.h"
#include "service/core/status.h"

namespace placegraph::bench::fastdds_raw {

class RawParticipant {
 public:
  // kFailedPrecondition when the loaded profile uses the builtin transports (not confined).
  static Result<std::unique_ptr<RawParticipant>> Create(const RawSettings& settings,
                                                       const std::string& name);
  ~RawParticipant();

  // Topic 0 is keyframes, 1 detections.
  Status CreateWriters();
  // `on_sample(topic)` runs on Fast DDS's receive thread for every sample taken.
  Status CreateReaders(std::function<void(int topic)> on_sample);
  int MatchedReaders(int topic) const;
  Status Write(int topic, Octets& sample);

 private:
  RawParticipant(const RawSettings& settings, eprosima::fastdds::dds::DomainParticipant* p);
  class Listener;

  const RawSettings settings_;
  eprosima::fastdds::dds::DomainParticipant* const participant_;
  std::array<eprosima::fastdds::dds::Topic*, 2> topics_{};
  std::array<eprosima::fastdds::dds::DataWriter*, 2> writers_{};
  std::array<std::unique_ptr<Listener>, 2> listeners_;
};

}  // namespace placegraph::bench::fastdds_raw

#endif  // PLACEGRAPH_BENCH_FASTDDS_RAW_RAW_PARTICIPANT_H_
