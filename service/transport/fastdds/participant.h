// Owns the one Fast DDS DomainParticipant of a FastDdsTransport, its publisher, subscriber and
// topics, and every reader and writer made through it. FastDdsTransport is its only user.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_PARTICIPANT_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_PARTICIPANT_H_

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::fastdds {

class Participant {
 public:
  // Loads the XML profiles (FASTRTPS_DEFAULT_PROFILES_FILE), applies the loopback guard when
  // LoopbackRequired(options), and creates the participant on options.domain_id. Errors:
  // kFailedPrecondition from the guard, kUnavailable when Fast DDS refuses an entity.
  static Result<std::unique_ptr<Participant>> Create(const TransportOptions& options);

  // Deletes every reader, writer and topic, then the participant. Listeners given to
  // CreateReader must stay alive until this returns.
  ~Participant();

  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // Creates a writer (reader) on topic `topic_name` of `type`, creating the topic on first use.
  // Thread-safe. kUnavailable when Fast DDS refuses (e.g. inconsistent QoS).
  Result<eprosima::fastdds::dds::DataWriter*> CreateWriter(
      const std::string& topic_name, eprosima::fastdds::dds::TypeSupport type,
      const eprosima::fastdds::dds::DataWriterQos& qos);
  Result<eprosima::fastdds::dds::DataReader*> CreateReader(
      const std::string& topic_name, eprosima::fastdds::dds::TypeSupport type,
      const eprosima::fastdds::dds::DataReaderQos& qos,
      eprosima::fastdds::dds::DataReaderListener* listener);

  // The participant's GUID prefix in hex (24 characters): unique per participant.
  const std::string& guid_prefix() const { return guid_prefix_; }

 private:
  explicit Participant(eprosima::fastdds::dds::DomainParticipant* participant);
  Result<eprosima::fastdds::dds::Topic*> FindOrCreateTopic(
      const std::string& topic_name, eprosima::fastdds::dds::TypeSupport type);

  eprosima::fastdds::dds::DomainParticipant* const participant_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::string guid_prefix_;
  std::mutex mutex_;  // guards topics_ and entity creation
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_PARTICIPANT_H_
