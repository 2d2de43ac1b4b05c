#include "service/transport/fastdds/participant.h"

#include <cstdio>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "service/transport/fastdds/loopback_guard.h"

namespace placegraph::transport::fastdds {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::string Hex(const unsigned char* bytes, size_t size) {
  std::string hex;
  char digits[3];
  for (size_t i = 0; i < size; ++i) {
    std::snprintf(digits, sizeof(digits), "%02x", bytes[i]);
    hex += digits;
  }
  return hex;
}

}  // namespace

Result<std::unique_ptr<Participant>> Participant::Create(const TransportOptions& options) {
  dds::DomainParticipantFactory* factory = dds::DomainParticipantFactory::get_instance();
  // The default participant QoS reflects the XML profile only once the profiles are loaded;
  // the guard must see that QoS, not the compiled-in one.
  if (factory->load_profiles() != ReturnCode_t::RETCODE_OK) {
    return FailedPrecondition(
        "Fast DDS could not load its XML profiles "
        "(FASTRTPS_DEFAULT_PROFILES_FILE)");
  }
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  if (LoopbackRequired(options)) {
    Status guard = CheckLoopbackOnly(qos);
    if (!guard.ok()) return guard;
  }
  qos.name(options.participant_name);
  dds::DomainParticipant* participant = factory->create_participant(options.domain_id, qos);
  if (participant == nullptr) {
    return Unavailable("Fast DDS refused to create a participant on domain " +
                       std::to_string(options.domain_id));
  }
  std::unique_ptr<Participant> result(new Participant(participant));
  result->publisher_ = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  result->subscriber_ = participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (result->publisher_ == nullptr || result->subscriber_ == nullptr) {
    return Unavailable("Fast DDS refused to create a publisher or subscriber");
  }
  return result;
}

Participant::Participant(dds::DomainParticipant* participant) : participant_(participant) {
  const auto& prefix = participant->guid().guidPrefix;
  guid_prefix_ = Hex(prefix.value, sizeof(prefix.value));
}

Participant::~Participant() {
  // Fast DDS 2.9.1 releases a deleted writer's samples without the lock its periodic heartbeat
  // takes, and a heartbeat then reading a released sample loops forever (fixed upstream in
  // eProsima/Fast-DDS#4076, not in Debian 12's 2.9.1): seen as a placegraph-sim that printed its
  // summary and never exited. Emptying each history first, under that lock, leaves deletion
  // nothing to release. The history dies with the writer anyway.
  std::vector<dds::DataWriter*> writers;
  if (publisher_ != nullptr && publisher_->get_datawriters(writers)) {
    for (dds::DataWriter* writer : writers) {
      size_t removed = 0;
      writer->clear_history(&removed);
    }
  }
  // Deleting a reader waits for a listener call in progress on the receive threads.
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Result<dds::Topic*> Participant::FindOrCreateTopic(const std::string& topic_name,
                                                   dds::TypeSupport type) {
  auto it = topics_.find(topic_name);
  if (it != topics_.end()) return it->second;
  if (participant_->find_type(type.get_type_name()).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    return Unavailable("Fast DDS refused to register type " + type.get_type_name());
  }
  dds::Topic* topic =
      participant_->create_topic(topic_name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) return Unavailable("Fast DDS refused to create topic " + topic_name);
  topics_.emplace(topic_name, topic);
  return topic;
}

Result<dds::DataWriter*> Participant::CreateWriter(const std::string& topic_name,
                                                   dds::TypeSupport type,
                                                   const dds::DataWriterQos& qos) {
  std::lock_guard<std::mutex> lock(mutex_);
  Result<dds::Topic*> topic = FindOrCreateTopic(topic_name, type);
  if (!topic.ok()) return topic.status();
  dds::DataWriter* writer = publisher_->create_datawriter(*topic, qos);
  if (writer == nullptr) return Unavailable("Fast DDS refused to create a writer on " + topic_name);
  return writer;
}

Result<dds::DataReader*> Participant::CreateReader(const std::string& topic_name,
                                                   dds::TypeSupport type,
                                                   const dds::DataReaderQos& qos,
                                                   dds::DataReaderListener* listener) {
  std::lock_guard<std::mutex> lock(mutex_);
  Result<dds::Topic*> topic = FindOrCreateTopic(topic_name, type);
  if (!topic.ok()) return topic.status();
  dds::DataReader* reader = subscriber_->create_datareader(*topic, qos, listener);
  if (reader == nullptr) return Unavailable("Fast DDS refused to create a reader on " + topic_name);
  return reader;
}

}  // namespace placegraph::transport::fastdds
