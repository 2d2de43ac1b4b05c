// The Cyclone DDS ParticipantInterface: one participant (C API) with its topics, typed writers,
// and one ReaderThread per reader that copies each sample to its core type.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include <dds/dds.h>

#include "service/transport/cyclonedds/conversions.h"
#include "service/transport/cyclonedds/deserialization_log.h"
#include "service/transport/cyclonedds/endpoint_qos.h"
#include "service/transport/cyclonedds/loopback_guard.h"
#include "service/transport/cyclonedds/reader_thread.h"
#include "service/transport/cyclonedds/security_properties.h"
#include "service/transport/cyclonedds/wire_types.h"
#include "service/transport/vendor_adapters.h"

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

template <typename Core>
class Writer final : public WriterInterface {
 public:
  Writer(dds_entity_t parent, dds_entity_t topic, const EndpointSpec& spec,
         dds_entity_t writer)
      : parent_(parent), topic_(topic), spec_(spec), writer_(writer) {}

  Status Write(WireMessageRef message, const Correlation& correlation) override {
    WireOf<Core> wire{};
    WireBuffers buffers;
    CopyToWire(*std::get<const Core*>(message), correlation, wire, buffers);
    const dds_return_t code = dds_write(writer_, &wire);
    if (code == DDS_RETCODE_OK) return Status::Ok();
    std::string why = dds_strretcode(code);
    if (code == DDS_RETCODE_TIMEOUT || code == DDS_RETCODE_OUT_OF_RESOURCES) {
      why += ": writer history full of unacknowledged samples";
    }
    return Unavailable("Cyclone DDS refused the write on " + spec_.topic_name + " (" + why + ")");
  }

  // Cyclone has no clear_history, and unregistering the (single) instance, which does drop the
  // transient-local history, makes a Fast DDS reader stop acknowledging that writer now and then
  // (measured: a Cyclone robot's writes blocked for over 30 s against a Fast DDS daemon). A fresh
  // writer has an empty history; the old one lingers until its last samples are acknowledged (at
  // most 1 s, Cyclone's WriterLingerDuration).
  Status ClearHistory() override {
    const dds_entity_t fresh =
        dds_create_writer(parent_, topic_, WriterQos(spec_.qos).get(), nullptr);
    if (fresh < 0) return CycloneError("Cyclone DDS refused a writer on " + spec_.topic_name, fresh);
    const dds_entity_t old = std::exchange(writer_, fresh);
    if (dds_return_t code = dds_delete(old); code != DDS_RETCODE_OK) {
      return CycloneError("Cyclone DDS could not delete the old writer of " + spec_.topic_name,
                          code);
    }
    return Status::Ok();
  }

  Result<bool> WaitForAcknowledgments(std::chrono::milliseconds max_wait) override {
    const dds_return_t acked = dds_wait_for_acks(writer_, DDS_MSECS(max_wait.count()));
    if (acked == DDS_RETCODE_TIMEOUT) return false;
    if (acked != DDS_RETCODE_OK) {
      return CycloneError(
          "Cyclone DDS could not wait for the acknowledgements of " + spec_.topic_name, acked);
    }
    return true;
  }

  int MatchedReaders() override {
    dds_publication_matched_status_t status;
    if (dds_get_publication_matched_status(writer_, &status) != DDS_RETCODE_OK) return 0;
    return static_cast<int>(status.current_count);
  }

 private:
  const dds_entity_t parent_;
  const dds_entity_t topic_;
  const EndpointSpec spec_;
  dds_entity_t writer_;
};

class Reader final : public ReaderInterface {
 public:
  explicit Reader(dds_entity_t reader) : reader_(reader) {}
  int MatchedWriters() override {
    dds_subscription_matched_status_t status;
    if (dds_get_subscription_matched_status(reader_, &status) != DDS_RETCODE_OK) return 0;
    return static_cast<int>(status.current_count);
  }

 private:
  const dds_entity_t reader_;
};

class Participant final : public ParticipantInterface {
 public:
  static Result<std::unique_ptr<ParticipantInterface>> Create(const TransportOptions& options);

  ~Participant() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto& thread : reader_threads_) thread->Stop();
    }
    // Deletes every topic, reader, writer, waitset and condition with it.
    dds_delete(participant_);
    if (watch_ != 0) StopWatching(watch_);
  }

  void SetUndecodableCallback(UndecodableCallback callback) override {
    watch_ = WatchDeserializationFailures(std::move(callback));
  }

  Result<std::unique_ptr<WriterInterface>> CreateWriter(const EndpointSpec& spec) override;
  Result<std::unique_ptr<ReaderInterface>> CreateReader(const EndpointSpec& spec,
                                                        SampleCallback callback) override;
  const std::string& client_id() const override { return client_id_; }
  bool InCallback() const override { return ReaderThread::CurrentOwner() == this; }
  std::string_view CallbackRestriction() const override { return {}; }
  std::optional<std::vector<std::string>> PartitionsOf(
      const std::string& writer, std::chrono::milliseconds max_wait) const override {
    return partitions_.Find(writer, max_wait);
  }

 private:
  Participant(dds_entity_t participant, std::string guid)
      : participant_(participant), client_id_("cyclonedds-" + std::move(guid)) {}
  Result<dds_entity_t> FindOrCreateTopic(const std::string& topic_name,
                                         const dds_topic_descriptor_t* type);
  // The publisher (subscriber) of `partition`, made on first use by `create` into `groups`
  // ("": the participant itself, whose implicit ones use the default partition).
  using GroupFactory = dds_entity_t (*)(dds_entity_t, const dds_qos_t*, const dds_listener_t*);
  Result<dds_entity_t> GroupOf(std::map<std::string, dds_entity_t>& groups,
                               const std::string& partition, GroupFactory create, const char* what);

  const dds_entity_t participant_;
  const std::string client_id_;
  uint64_t watch_ = 0;  // of the deserialization log, 0 when none
  std::mutex mutex_;  // guards topics_ and reader_threads_
  std::map<std::string, dds_entity_t> topics_;
  std::map<std::string, dds_entity_t> publishers_;
  std::map<std::string, dds_entity_t> subscribers_;
  WriterPartitions partitions_;  // what the reader threads learned of each writer
  std::vector<std::unique_ptr<ReaderThread>> reader_threads_;  // stopped first
};

Result<std::unique_ptr<ParticipantInterface>> Participant::Create(
    const TransportOptions& options) {
  if (LoopbackRequired(options)) {
    if (Status guard = CheckLoopbackConfinement(options); !guard.ok()) return guard;
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_entity_name(qos, options.participant_name.c_str());
  SetSecurityProperties(options.security, qos);
  const dds_entity_t participant =
      dds_create_participant(static_cast<dds_domainid_t>(options.domain_id), qos, nullptr);
  dds_delete_qos(qos);
  if (participant < 0) {
    const std::string why =
        options.security.enabled()
            ? " with DDS Security (its log says which certificate, governance or permissions "
              "file it refused; identity " + options.security.identity_certificate + ")"
            : " (check CYCLONEDDS_URI)";
    return CycloneError("Cyclone DDS refused to create a participant on domain " +
                            std::to_string(options.domain_id) + why,
                        participant);
  }
  dds_guid_t guid;
  if (dds_return_t rc = dds_get_guid(participant, &guid); rc != DDS_RETCODE_OK) {
    dds_delete(participant);
    return CycloneError("Cyclone DDS gave no participant GUID", rc);
  }
  return std::unique_ptr<ParticipantInterface>(
      new Participant(participant, Hex(guid.v, sizeof(guid.v))));
}

Result<dds_entity_t> Participant::FindOrCreateTopic(const std::string& topic_name,
                                                    const dds_topic_descriptor_t* type) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = topics_.find(topic_name);
  if (it != topics_.end()) return it->second;
  const dds_entity_t topic =
      dds_create_topic(participant_, type, topic_name.c_str(), nullptr, nullptr);
  if (topic < 0) return CycloneError("Cyclone DDS refused to create topic " + topic_name, topic);
  topics_.emplace(topic_name, topic);
  return topic;
}

Result<dds_entity_t> Participant::GroupOf(std::map<std::string, dds_entity_t>& groups,
                                          const std::string& partition, GroupFactory create,
                                          const char* what) {
  if (partition.empty()) return participant_;
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = groups.find(partition); it != groups.end()) return it->second;
  QosPtr qos(dds_create_qos());
  dds_qset_partition1(qos.get(), partition.c_str());
  const dds_entity_t group = create(participant_, qos.get(), nullptr);
  if (group < 0) {
    return CycloneError(std::string("Cyclone DDS refused a ") + what + " in partition '" +
                            partition + "'",
                        group);
  }
  return groups[partition] = group;
}

Result<std::unique_ptr<WriterInterface>> Participant::CreateWriter(const EndpointSpec& spec) {
  return ForWireType(spec.wire_type, [&](auto type) -> Result<std::unique_ptr<WriterInterface>> {
    using Core = typename decltype(type)::type;
    Result<dds_entity_t> topic = FindOrCreateTopic(spec.topic_name, DescriptorOf<Core>());
    if (!topic.ok()) return topic.status();
    Result<dds_entity_t> publisher =
        GroupOf(publishers_, spec.qos.partition, &dds_create_publisher, "publisher");
    if (!publisher.ok()) return publisher.status();
    const dds_entity_t writer =
        dds_create_writer(*publisher, *topic, WriterQos(spec.qos).get(), nullptr);
    if (writer < 0) return CycloneError("Cyclone DDS refused a writer on " + spec.topic_name, writer);
    return std::unique_ptr<WriterInterface>(new Writer<Core>(*publisher, *topic, spec, writer));
  });
}

Result<std::unique_ptr<ReaderInterface>> Participant::CreateReader(const EndpointSpec& spec,
                                                                   SampleCallback callback) {
  return ForWireType(spec.wire_type, [&](auto type) -> Result<std::unique_ptr<ReaderInterface>> {
    using Core = typename decltype(type)::type;
    Result<dds_entity_t> topic = FindOrCreateTopic(spec.topic_name, DescriptorOf<Core>());
    if (!topic.ok()) return topic.status();
    Result<dds_entity_t> subscriber =
        GroupOf(subscribers_, spec.qos.partition, &dds_create_subscriber, "subscriber");
    if (!subscriber.ok()) return subscriber.status();
    const dds_entity_t reader =
        dds_create_reader(*subscriber, *topic, ReaderQos(spec.qos).get(), nullptr);
    if (reader < 0) return CycloneError("Cyclone DDS refused a reader on " + spec.topic_name, reader);
    Result<std::unique_ptr<ReaderThread>> thread = ReaderThread::Start(
        this, participant_, reader, DescriptorOf<Core>(), &partitions_,
        [callback = std::move(callback)](const void* sample, const std::string& writer) {
          Core core;
          Correlation correlation = CopyFromWire(*static_cast<const WireOf<Core>*>(sample), core);
          callback(WireMessage(std::in_place_type<Core>, std::move(core)), std::move(correlation),
                   writer);
        });
    if (!thread.ok()) return thread.status();
    std::lock_guard<std::mutex> lock(mutex_);
    reader_threads_.push_back(std::move(*thread));
    return std::unique_ptr<ReaderInterface>(new Reader(reader));
  });
}

}  // namespace

Result<std::unique_ptr<ParticipantInterface>> CreateParticipant(const TransportOptions& options) {
  return Participant::Create(options);
}

Status CheckLoopbackConfinement(const TransportOptions& options) {
  return CheckLoopbackOnly(std::getenv("CYCLONEDDS_URI"), options.domain_id);
}

}  // namespace placegraph::transport::cyclonedds
