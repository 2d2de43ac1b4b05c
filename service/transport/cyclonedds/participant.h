// Owns the one Cyclone DDS participant of a CycloneDdsTransport, its topics, and every reader and
// writer made through it (all deleted with the participant). CycloneDdsTransport is its only user.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_PARTICIPANT_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_PARTICIPANT_H_

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <dds/dds.h>

#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::cyclonedds {

// A failed Cyclone call as a Status: kUnavailable "<what>: <Cyclone's reason>".
Status CycloneError(const std::string& what, dds_return_t code);

class Participant {
 public:
  // Applies the loopback guard when LoopbackRequired(options) (checking CYCLONEDDS_URI, which
  // Cyclone reads when the first participant of a domain is made), then creates the participant
  // on options.domain_id. Errors: kFailedPrecondition from the guard, kUnavailable when Cyclone
  // refuses the participant (e.g. no free participant index or an invalid configuration).
  static Result<std::unique_ptr<Participant>> Create(const TransportOptions& options);

  // Deletes the participant and with it every topic, reader, writer, waitset and condition.
  ~Participant();

  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // Creates a writer (reader) on topic `topic_name` of `type`, creating the topic on first use.
  // Thread-safe. kUnavailable when Cyclone refuses (e.g. inconsistent QoS).
  Result<dds_entity_t> CreateWriter(const std::string& topic_name,
                                    const dds_topic_descriptor_t* type, const dds_qos_t* qos);
  Result<dds_entity_t> CreateReader(const std::string& topic_name,
                                    const dds_topic_descriptor_t* type, const dds_qos_t* qos);

  dds_entity_t handle() const { return participant_; }
  // The participant's GUID in hex (32 characters): unique per participant.
  const std::string& guid() const { return guid_; }

 private:
  Participant(dds_entity_t participant, std::string guid);
  Result<dds_entity_t> FindOrCreateTopic(const std::string& topic_name,
                                         const dds_topic_descriptor_t* type);

  const dds_entity_t participant_;
  const std::string guid_;
  std::mutex mutex_;  // guards topics_
  std::map<std::string, dds_entity_t> topics_;
};

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_PARTICIPANT_H_
