#include "service/transport/cyclonedds/participant.h"

#include <cstdio>
#include <cstdlib>

#include "service/transport/cyclonedds/loopback_guard.h"

namespace placegraph::transport::cyclonedds {
namespace {

std::string Hex(const uint8_t* bytes, size_t size) {
  std::string hex;
  char digits[3];
  for (size_t i = 0; i < size; ++i) {
    std::snprintf(digits, sizeof(digits), "%02x", bytes[i]);
    hex += digits;
  }
  return hex;
}

}  // namespace

Status CycloneError(const std::string& what, dds_return_t code) {
  return Unavailable(what + ": " + dds_strretcode(code));
}

Result<std::unique_ptr<Participant>> Participant::Create(const TransportOptions& options) {
  if (LoopbackRequired(options)) {
    Status guard = CheckLoopbackOnly(std::getenv("CYCLONEDDS_URI"), options.domain_id);
    if (!guard.ok()) return guard;
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_entity_name(qos, options.participant_name.c_str());
  const dds_entity_t participant =
      dds_create_participant(static_cast<dds_domainid_t>(options.domain_id), qos, nullptr);
  dds_delete_qos(qos);
  if (participant < 0) {
    return CycloneError("Cyclone DDS refused to create a participant on domain " +
                            std::to_string(options.domain_id) + " (check CYCLONEDDS_URI)",
                        participant);
  }
  dds_guid_t guid;
  if (dds_return_t rc = dds_get_guid(participant, &guid); rc != DDS_RETCODE_OK) {
    dds_delete(participant);
    return CycloneError("Cyclone DDS gave no participant GUID", rc);
  }
  return std::unique_ptr<Participant>(
      new Participant(participant, Hex(guid.v, sizeof(guid.v))));
}

Participant::Participant(dds_entity_t participant, std::string guid)
    : participant_(participant), guid_(std::move(guid)) {}

Participant::~Participant() { dds_delete(participant_); }

Result<dds_entity_t> Participant::FindOrCreateTopic(const std::string& topic_name,
                                                    const dds_topic_descriptor_t* type) {
  auto it = topics_.find(topic_name);
  if (it != topics_.end()) return it->second;
  const dds_entity_t topic =
      dds_create_topic(participant_, type, topic_name.c_str(), nullptr, nullptr);
  if (topic < 0) return CycloneError("Cyclone DDS refused to create topic " + topic_name, topic);
  topics_.emplace(topic_name, topic);
  return topic;
}

Result<dds_entity_t> Participant::CreateWriter(const std::string& topic_name,
                                               const dds_topic_descriptor_t* type,
                                               const dds_qos_t* qos) {
  std::lock_guard<std::mutex> lock(mutex_);
  Result<dds_entity_t> topic = FindOrCreateTopic(topic_name, type);
  if (!topic.ok()) return topic.status();
  const dds_entity_t writer = dds_create_writer(participant_, *topic, qos, nullptr);
  if (writer < 0) return CycloneError("Cyclone DDS refused a writer on " + topic_name, writer);
  return writer;
}

Result<dds_entity_t> Participant::CreateReader(const std::string& topic_name,
                                               const dds_topic_descriptor_t* type,
                                               const dds_qos_t* qos) {
  std::lock_guard<std::mutex> lock(mutex_);
  Result<dds_entity_t> topic = FindOrCreateTopic(topic_name, type);
  if (!topic.ok()) return topic.status();
  const dds_entity_t reader = dds_create_reader(participant_, *topic, qos, nullptr);
  if (reader < 0) return CycloneError("Cyclone DDS refused a reader on " + topic_name, reader);
  return reader;
}

}  // namespace placegraph::transport::cyclonedds
