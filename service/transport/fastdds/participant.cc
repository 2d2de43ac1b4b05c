// The Fast DDS ParticipantInterface: one DomainParticipant with its publisher, subscriber and
// topics, typed writers, and one listener per reader that copies each sample to its core type.
#include <array>
#include <atomic>
#include <condition_variable>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "service/transport/fastdds/conversions.h"
#include "service/transport/fastdds/endpoint_qos.h"
#include "service/transport/fastdds/loopback_guard.h"
#include "service/transport/fastdds/received_sample.h"
#include "service/transport/fastdds/security_properties.h"
#include "service/transport/fastdds/wire_types.h"
#include "service/transport/vendor_adapters.h"
#include "service/transport/writer_partitions.h"

namespace placegraph::transport::fastdds {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// Fast DDS 2.9 deadlocks when a reader's callback creates an entity of the same participant (the
// receive thread holds the lock that creation needs), and a reply can never reach a Call made
// from the thread that would deliver it.
constexpr std::string_view kCallbackRestriction =
    "Fast DDS 2.9 deadlocks creating an entity on its receive thread, and a reply cannot reach a "
    "Call waiting on the thread that delivers it";

std::string Hex(const unsigned char* bytes, size_t size) {
  std::string hex;
  char digits[3];
  for (size_t i = 0; i < size; ++i) {
    std::snprintf(digits, sizeof(digits), "%02x", bytes[i]);
    hex += digits;
  }
  return hex;
}

// The GUID of a sample's writer: 32 hex digits, prefix then entity id (as Cyclone prints them).
std::string WriterGuid(const eprosima::fastrtps::rtps::GUID_t& guid) {
  return Hex(guid.guidPrefix.value, sizeof(guid.guidPrefix.value)) +
         Hex(guid.entityId.value, sizeof(guid.entityId.value));
}

template <typename Core>
dds::TypeSupport TypeSupportOf() {
  return dds::TypeSupport(new ReceivedPubSubType<Core>());
}

Status WriteSample(dds::DataWriter* writer, const void* sample, const std::string& topic_name) {
  // DataWriter::write takes a non-const pointer but only serializes the sample.
  const ReturnCode_t code =
      writer->write(const_cast<void*>(sample), eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
  if (code == ReturnCode_t::RETCODE_OK) return Status::Ok();
  std::string why = "return code " + std::to_string(code());
  if (code == ReturnCode_t::RETCODE_TIMEOUT || code == ReturnCode_t::RETCODE_OUT_OF_RESOURCES) {
    why += ": writer history full of unacknowledged samples";
  }
  return Unavailable("Fast DDS refused the write on " + topic_name + " (" + why + ")");
}

template <typename Core>
class Writer final : public WriterInterface {
 public:
  Writer(dds::DataWriter* writer, std::string topic_name)
      : writer_(writer), topic_name_(std::move(topic_name)) {}

  Status Write(WireMessageRef message, const Correlation& correlation) override {
    Received<Core> sample;
    CopyToWire(*std::get<const Core*>(message), correlation, sample.wire);
    Status written = WriteSample(writer_, &sample, topic_name_);
    if (written.ok()) written_since_clear_ = true;
    return written;
  }

  Status ClearHistory() override {
    // Fast DDS answers RETCODE_ERROR for an empty history; releasing one twice is no error.
    if (!written_since_clear_.exchange(false)) return Status::Ok();
    size_t removed = 0;
    if (writer_->clear_history(&removed) != ReturnCode_t::RETCODE_OK) {
      return Unavailable("Fast DDS could not clear the history of " + topic_name_);
    }
    return Status::Ok();
  }

  Result<bool> WaitForAcknowledgments(std::chrono::milliseconds max_wait) override {
    const eprosima::fastrtps::Duration_t wait(std::chrono::duration<long double>(max_wait).count());
    // RETCODE_ERROR (Fast DDS's answer on timeout too): some sample is not acknowledged yet.
    return writer_->wait_for_acknowledgments(wait) == ReturnCode_t::RETCODE_OK;
  }

  int MatchedReaders() override {
    dds::PublicationMatchedStatus status;
    if (writer_->get_publication_matched_status(status) != ReturnCode_t::RETCODE_OK) return 0;
    return status.current_count;
  }

 private:
  dds::DataWriter* const writer_;
  const std::string topic_name_;
  std::atomic<bool> written_since_clear_{false};
};

class Reader final : public ReaderInterface {
 public:
  explicit Reader(dds::DataReader* reader) : reader_(reader) {}
  int MatchedWriters() override {
    dds::SubscriptionMatchedStatus status;
    if (reader_->get_subscription_matched_status(status) != ReturnCode_t::RETCODE_OK) return 0;
    return status.current_count;
  }

 private:
  dds::DataReader* const reader_;
};

// A listener that takes every sample its reader holds and hands each valid one, copied to its
// core type, to a callback, one at a time, until Close(). The samples are taken on a thread of
// its own, in batches: Fast DDS 2.9 calls on_data_available on its receive thread for every
// arrival, and each take walks the reader's whole history (samples waiting behind a lost
// datagram included), so taking there starved the socket. With 20 robots replaying their
// history to a restarted daemon, the receive thread spent most of its time in those walks, the
// socket overflowed, and the robots never caught up (bench/faults, kill scenario).
class Listener : public dds::DataReaderListener {
 public:
  explicit Listener(const void* owner) : owner_(owner) { taker_ = std::thread([this] { RunTaker(); }); }
  ~Listener() override { Close(); }

  // Waits for a callback in progress, then makes every later one a no-op, so no callback runs
  // once the owner's destructor has passed this point, and stops the taking thread. Must not be
  // called from a callback.
  void Close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    {
      std::lock_guard<std::mutex> lock(signal_mutex_);
      stopping_ = true;
    }
    signal_.notify_one();
    if (taker_.joinable()) taker_.join();
  }

  // Only marks the reader for the taking thread: the receive thread goes back to its socket.
  void on_data_available(dds::DataReader* reader) override {
    {
      std::lock_guard<std::mutex> lock(signal_mutex_);
      reader_ = reader;
      pending_ = true;
    }
    signal_.notify_one();
  }

  // The owner whose callback runs on the calling thread, nullptr outside callbacks.
  static const void* CurrentOwner() { return current_owner_; }

 protected:
  // Takes and delivers everything `reader` holds. Called on the taking thread with mutex_ held.
  virtual void TakeAll(dds::DataReader* reader) = 0;

  const void* const owner_;

 private:
  // Marks the calling thread as running `owner_`'s callback for the scope's lifetime.
  class Scope {
   public:
    explicit Scope(const void* owner) : previous_(current_owner_) { current_owner_ = owner; }
    ~Scope() { current_owner_ = previous_; }

   private:
    const void* const previous_;
  };

  void RunTaker() {
    std::unique_lock<std::mutex> signal(signal_mutex_);
    for (;;) {
      signal_.wait(signal, [this] { return pending_ || stopping_; });
      if (stopping_) return;
      pending_ = false;  // arrivals from here on are taken by the next round
      dds::DataReader* reader = reader_;
      signal.unlock();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!closed_) {
          Scope scope(owner_);
          TakeAll(reader);
        }
      }
      signal.lock();
    }
  }

  // Held for a whole TakeAll: the transport promises one sample at a time per topic.
  std::mutex mutex_;
  bool closed_ = false;
  std::mutex signal_mutex_;  // guards reader_, pending_, stopping_
  std::condition_variable signal_;
  dds::DataReader* reader_ = nullptr;
  bool pending_ = false;
  bool stopping_ = false;
  std::thread taker_;  // last: started once everything above exists
  static inline thread_local const void* current_owner_ = nullptr;
};

template <typename Core>
class TypedListener final : public Listener {
 public:
  TypedListener(const void* owner, std::string topic_name, SampleCallback callback,
                const UndecodableCallback* undecodable)
      : Listener(owner),
        topic_name_(std::move(topic_name)),
        callback_(std::move(callback)),
        undecodable_(undecodable) {}
  ~TypedListener() override { Close(); }

 private:
  // Samples per take: one walk of the reader's history hands over up to this many.
  static constexpr int32_t kBatch = 256;

  void TakeAll(dds::DataReader* reader) override {
    dds::LoanableSequence<Received<Core>> samples(kBatch);
    dds::SampleInfoSeq infos(kBatch);
    while (reader->take(samples, infos, kBatch) == ReturnCode_t::RETCODE_OK && samples.length() > 0) {
      for (dds::LoanableCollection::size_type i = 0; i < samples.length(); ++i) Deliver(samples[i], infos[i]);
      samples.length(0);
      infos.length(0);
    }
  }

  void Deliver(Received<Core>& sample, const dds::SampleInfo& info) {
    // Samples without valid data only announce a writer's disposal or departure.
    if (!info.valid_data) return;
    const std::string writer = WriterGuid(info.sample_identity.writer_guid());
    if (!sample.fault.empty()) {
      if (*undecodable_) (*undecodable_)(topic_name_, writer, sample.fault);
      return;
    }
    Core core;
    Correlation correlation = CopyFromWire(sample.wire, core);
    RestoreIds(sample.ids, core);
    callback_(WireMessage(std::in_place_type<Core>, std::move(core)), std::move(correlation), writer);
  }

  const std::string topic_name_;
  const SampleCallback callback_;
  const UndecodableCallback* const undecodable_;  // the participant's; set before any reader
};

// The publisher or subscriber of `partition` in `groups`, made by `create` with `qos` in that
// partition on first use ("": the default partition).
template <typename Group, typename Qos, typename Create>
Result<Group*> GroupOf(std::map<std::string, Group*>& groups, const std::string& partition, Qos qos,
                       Create create, const char* what) {
  if (auto it = groups.find(partition); it != groups.end()) return it->second;
  if (!partition.empty()) qos.partition().push_back(partition.c_str());
  Group* group = create(qos);
  if (group == nullptr) {
    return Unavailable(std::string("Fast DDS refused a ") + what + " in partition '" + partition + "'");
  }
  return groups[partition] = group;
}

// Records the partitions of every remote writer discovery reports (DDS Security binds a robot's
// identity to its partition).
class DiscoveryListener final : public dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
    const std::string writer = WriterGuid(info.info.guid());
    if (info.status == Status::REMOVED_WRITER) {
      partitions.Forget(writer);
      return;
    }
    partitions.Record(writer, info.info.m_qos.m_partition.names());
  }
  WriterPartitions partitions;
};

class Participant final : public ParticipantInterface {
 public:
  static Result<std::unique_ptr<ParticipantInterface>> Create(const TransportOptions& options);
  ~Participant() override;

  Result<std::unique_ptr<WriterInterface>> CreateWriter(const EndpointSpec& spec) override;
  Result<std::unique_ptr<ReaderInterface>> CreateReader(const EndpointSpec& spec,
                                                        SampleCallback callback) override;
  void SetUndecodableCallback(UndecodableCallback callback) override {
    undecodable_ = std::move(callback);
  }
  const std::string& client_id() const override { return client_id_; }
  bool InCallback() const override { return Listener::CurrentOwner() == this; }
  std::string_view CallbackRestriction() const override { return kCallbackRestriction; }
  std::optional<std::vector<std::string>> PartitionsOf(
      const std::string& writer, std::chrono::milliseconds max_wait) const override {
    return discovery_->partitions.Find(writer, max_wait);
  }

 private:
  Participant(dds::DomainParticipant* participant, std::unique_ptr<DiscoveryListener> discovery);
  Result<dds::Topic*> FindOrCreateTopic(const std::string& topic_name, dds::TypeSupport type);
  // The publisher (subscriber) of `partition`, made on first use; "" is the default partition.
  Result<dds::Publisher*> PublisherOf(const std::string& partition);
  Result<dds::Subscriber*> SubscriberOf(const std::string& partition);

  const std::unique_ptr<DiscoveryListener> discovery_;  // outlives the participant
  dds::DomainParticipant* const participant_;
  std::map<std::string, dds::Publisher*> publishers_;
  std::map<std::string, dds::Subscriber*> subscribers_;
  std::string client_id_;
  std::mutex mutex_;  // guards topics_, listeners_ and entity creation
  std::map<std::string, dds::Topic*> topics_;
  std::vector<std::unique_ptr<Listener>> listeners_;  // closed before anything is deleted
  UndecodableCallback undecodable_;
};

Result<std::unique_ptr<ParticipantInterface>> Participant::Create(
    const TransportOptions& options) {
  if (Status guard = CheckLoopbackConfinement(options); !guard.ok()) return guard;
  dds::DomainParticipantFactory* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(options.participant_name);
  if (const auto period = std::chrono::nanoseconds(options.announcement_period); period.count() > 0) {
    qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
        eprosima::fastrtps::Duration_t(static_cast<int32_t>(period.count() / 1000000000),
                                       static_cast<uint32_t>(period.count() % 1000000000));
  }
  AddSecurityProperties(options.security, qos);
  auto discovery = std::make_unique<DiscoveryListener>();
  // No status goes to this listener (readers have their own); discovery callbacks always do.
  dds::DomainParticipant* participant = factory->create_participant(
      options.domain_id, qos, discovery.get(), dds::StatusMask::none());
  if (participant == nullptr) {
    return Unavailable(
        "Fast DDS refused to create a participant on domain " + std::to_string(options.domain_id) +
        (options.security.enabled()
             ? " with DDS Security (its log above says which certificate, governance or "
               "permissions file it refused; identity " + options.security.identity_certificate + ")"
             : ""));
  }
  std::unique_ptr<Participant> result(new Participant(participant, std::move(discovery)));
  if (!result->PublisherOf("").ok() || !result->SubscriberOf("").ok()) {
    return Unavailable("Fast DDS refused to create a publisher or subscriber");
  }
  return std::unique_ptr<ParticipantInterface>(std::move(result));
}

Result<dds::Publisher*> Participant::PublisherOf(const std::string& partition) {
  return GroupOf(publishers_, partition, dds::PUBLISHER_QOS_DEFAULT,
                 [this](const dds::PublisherQos& qos) { return participant_->create_publisher(qos); },
                 "publisher");
}

Result<dds::Subscriber*> Participant::SubscriberOf(const std::string& partition) {
  return GroupOf(subscribers_, partition, dds::SUBSCRIBER_QOS_DEFAULT,
                 [this](const dds::SubscriberQos& qos) { return participant_->create_subscriber(qos); },
                 "subscriber");
}

Participant::Participant(dds::DomainParticipant* participant,
                         std::unique_ptr<DiscoveryListener> discovery)
    : discovery_(std::move(discovery)), participant_(participant) {
  const auto& prefix = participant->guid().guidPrefix;
  client_id_ = "fastdds-" + Hex(prefix.value, sizeof(prefix.value));
}

Participant::~Participant() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& listener : listeners_) listener->Close();
  }
  // Fast DDS 2.9.1 releases a deleted writer's samples without the lock its periodic heartbeat
  // takes, and a heartbeat then reading a released sample loops forever (fixed upstream in
  // eProsima/Fast-DDS#4076, not in Debian 12's 2.9.1): seen as a placegraph-sim that printed its
  // summary and never exited. Emptying each history first, under that lock, leaves deletion
  // nothing to release. The history dies with the writer anyway.
  for (auto& [partition, publisher] : publishers_) {
    std::vector<dds::DataWriter*> writers;
    if (!publisher->get_datawriters(writers)) continue;
    for (dds::DataWriter* writer : writers) {
      size_t removed = 0;
      writer->clear_history(&removed);
    }
  }
  // Deleting a reader waits for a listener call in progress on the receive threads; the
  // listeners themselves go after the participant, with listeners_.
  participant_->delete_contained_entities();
  participant_->set_listener(nullptr);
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

Result<std::unique_ptr<WriterInterface>> Participant::CreateWriter(const EndpointSpec& spec) {
  return ForWireType(spec.wire_type, [&](auto type) -> Result<std::unique_ptr<WriterInterface>> {
    using Core = typename decltype(type)::type;
    std::lock_guard<std::mutex> lock(mutex_);
    Result<dds::Topic*> topic = FindOrCreateTopic(spec.topic_name, TypeSupportOf<Core>());
    if (!topic.ok()) return topic.status();
    Result<dds::Publisher*> publisher = PublisherOf(spec.qos.partition);
    if (!publisher.ok()) return publisher.status();
    dds::DataWriter* writer = (*publisher)->create_datawriter(*topic, WriterQos(spec.qos));
    if (writer == nullptr) {
      return Unavailable("Fast DDS refused to create a writer on " + spec.topic_name);
    }
    return std::unique_ptr<WriterInterface>(new Writer<Core>(writer, spec.topic_name));
  });
}

Result<std::unique_ptr<ReaderInterface>> Participant::CreateReader(const EndpointSpec& spec,
                                                                   SampleCallback callback) {
  return ForWireType(spec.wire_type, [&](auto type) -> Result<std::unique_ptr<ReaderInterface>> {
    using Core = typename decltype(type)::type;
    std::lock_guard<std::mutex> lock(mutex_);
    Result<dds::Topic*> topic = FindOrCreateTopic(spec.topic_name, TypeSupportOf<Core>());
    if (!topic.ok()) return topic.status();
    auto listener = std::make_unique<TypedListener<Core>>(this, spec.topic_name, std::move(callback),
                                                          &undecodable_);
    Result<dds::Subscriber*> subscriber = SubscriberOf(spec.qos.partition);
    if (!subscriber.ok()) return subscriber.status();
    dds::DataReader* reader =
        (*subscriber)->create_datareader(*topic, ReaderQos(spec.qos), listener.get());
    if (reader == nullptr) {
      return Unavailable("Fast DDS refused to create a reader on " + spec.topic_name);
    }
    listeners_.push_back(std::move(listener));
    return std::unique_ptr<ReaderInterface>(new Reader(reader));
  });
}

}  // namespace

Result<std::unique_ptr<ParticipantInterface>> CreateParticipant(const TransportOptions& options) {
  return Participant::Create(options);
}

Status CheckLoopbackConfinement(const TransportOptions& options) {
  dds::DomainParticipantFactory* factory = dds::DomainParticipantFactory::get_instance();
  // The default participant QoS reflects the XML profile only once the profiles are loaded;
  // the guard must see that QoS, not the compiled-in one.
  if (factory->load_profiles() != ReturnCode_t::RETCODE_OK) {
    return FailedPrecondition(
        "Fast DDS could not load its XML profiles (FASTRTPS_DEFAULT_PROFILES_FILE)");
  }
  if (!LoopbackRequired(options)) return Status::Ok();
  return CheckLoopbackOnly(factory->get_default_participant_qos());
}

}  // namespace placegraph::transport::fastdds
