#include "service/transport/cyclonedds/cyclonedds_transport.h"

#include <array>
#include <atomic>
#include <cassert>
#include <mutex>
#include <shared_mutex>
#include <utility>
#include <variant>
#include <vector>

#include "service/transport/cyclonedds/conversions.h"
#include "service/transport/cyclonedds/endpoint_qos.h"
#include "service/transport/cyclonedds/participant.h"
#include "service/transport/cyclonedds/reader_thread.h"
#include "service/transport/cyclonedds/wire_types.h"
#include "service/transport/fastdds/service_client.h"
#include "service/transport/message_dispatch.h"
#include "service/transport/reply_cache.h"

namespace placegraph::transport::cyclonedds {
namespace {

// Vendor-neutral despite its folder: sequence numbers, waiting and re-sending (service_client.h).
using fastdds::ServiceClient;

Status WriteSample(dds_entity_t writer, const void* sample, const std::string& topic_name) {
  const dds_return_t code = dds_write(writer, sample);
  if (code == DDS_RETCODE_OK) return Status::Ok();
  std::string why = dds_strretcode(code);
  if (code == DDS_RETCODE_TIMEOUT || code == DDS_RETCODE_OUT_OF_RESOURCES) {
    why += ": writer history full of unacknowledged samples";
  }
  return Unavailable("Cyclone DDS refused the write on " + topic_name + " (" + why + ")");
}

// Readers matched with `writer` now; 0 when Cyclone cannot tell.
int MatchedReadersOf(dds_entity_t writer) {
  dds_publication_matched_status_t status;
  if (dds_get_publication_matched_status(writer, &status) != DDS_RETCODE_OK) return 0;
  return static_cast<int>(status.current_count);
}

// "map_query" from "placegraph/v1/map_query/request".
std::string ServiceShortName(Service service) {
  std::string name = ServiceRequestTopicName(service);
  name.erase(name.rfind('/'));
  return name.substr(name.rfind('/') + 1);
}

// The server side of one request: read it and run the handler. Every failure becomes an error
// reply, so the caller always hears back.
template <typename CoreRequest>
ReplyOf<CoreRequest> Answer(const WireOf<CoreRequest>& wire,
                            const std::function<Reply(const Request&)>& handler) {
  using CoreReply = ReplyOf<CoreRequest>;
  CoreReply failed;
  CoreRequest request;
  if (Status read = FromWire(wire, request); !read.ok()) {
    failed.status = InvalidArgument("request could not be read: " + read.message());
    return failed;
  }
  Reply reply = handler(Request(std::in_place_type<CoreRequest>, std::move(request)));
  if (CoreReply* typed = std::get_if<CoreReply>(&reply)) return std::move(*typed);
  failed.status = Internal("the handler answered with another service's reply");
  return failed;
}

// Writes `reply` echoing `correlation`; a reply over the IDL's bounds goes out as a kInternal
// error naming the bound instead.
template <typename CoreReply>
Status WriteReply(dds_entity_t writer, const CoreReply& reply, const Correlation& correlation,
                  const std::string& topic_name) {
  WireOf<CoreReply> wire{};
  WireBuffers buffers;
  if (Status converted = ToWire(reply, correlation, wire, buffers); !converted.ok()) {
    wire = WireOf<CoreReply>{};
    ToWire(Internal("reply does not fit the IDL: " + converted.message()), correlation,
           wire.header);
  }
  return WriteSample(writer, &wire, topic_name);
}

}  // namespace

struct CycloneDdsTransport::Impl {
  struct ClientEndpoints {
    dds_entity_t request_writer = 0;
    dds_entity_t reply_reader = 0;
    std::unique_ptr<ServiceClient> client;
  };

  // A topic's writer. Writes share `mutex`; ReleaseHistory replaces `handle` holding it alone.
  struct TopicWriter {
    std::shared_mutex mutex;
    dds_entity_t handle = 0;  // 0 until created
  };

  Status EnsureWriter(Topic topic);
  // Swaps `writer` (its mutex held alone) for a fresh one, which has an empty history.
  Status ReplaceWriter(Topic topic, TopicWriter& writer);
  // Creates a writer of `topic` with its QoS into `writer`.
  Status CreateWriter(Topic topic, dds_entity_t& writer);
  dds_entity_t Writer(Topic topic);
  Result<ClientEndpoints*> EnsureClient(Service service);
  // Starts the thread that feeds `reader`'s samples to `handler`.
  Status StartReader(dds_entity_t reader, ReaderThread::Handler handler);
  // The reader of `topic` and its thread, which converts each sample for `handler`.
  Status StartSubscription(Topic topic, std::function<void(TopicMessage)> handler);
  // The request reader and reply writer of `service`; the reader's thread answers with `handler`.
  Status StartServer(Service service, std::function<Reply(const Request&)> handler);
  // Takes `slot` (a topic's subscription or a service's server; kFailedPrecondition `refusal`
  // when taken already), runs `start`, and frees the slot again when that fails.
  template <typename Start>
  Status StartOnce(bool& slot, const std::string& refusal, Start start) {
    {
      std::lock_guard<std::mutex> lock(readers_mutex);
      if (slot) return FailedPrecondition(refusal);
      slot = true;
    }
    Status started = start();
    if (!started.ok()) {
      std::lock_guard<std::mutex> lock(readers_mutex);
      slot = false;
    }
    return started;
  }

  TransportOptions options;
  std::unique_ptr<Participant> participant;
  std::string client_id;
  std::array<std::atomic<uint64_t>, kTopicCount> dropped{};

  std::array<TopicWriter, kTopicCount> writers;
  std::mutex readers_mutex;
  std::array<bool, kTopicCount> subscribed{};
  std::array<bool, kServiceCount> served{};
  std::vector<std::unique_ptr<ReaderThread>> reader_threads;  // stopped first
  std::mutex clients_mutex;
  std::array<ClientEndpoints, kServiceCount> clients{};
};

Status CycloneDdsTransport::Impl::CreateWriter(Topic topic, dds_entity_t& writer) {
  return ForTopicType(topic, [&](auto type) {
    using Core = typename decltype(type)::type;
    Result<dds_entity_t> created = participant->CreateWriter(
        TopicName(topic), DescriptorOf<Core>(),
        WriterQos(QosClassOf(topic), options.ingest_history_limit).get());
    if (!created.ok()) return created.status();
    writer = *created;
    return Status::Ok();
  });
}

Status CycloneDdsTransport::Impl::EnsureWriter(Topic topic) {
  TopicWriter& writer = writers[static_cast<size_t>(topic)];
  {
    std::shared_lock<std::shared_mutex> lock(writer.mutex);
    if (writer.handle > 0) return Status::Ok();
  }
  std::unique_lock<std::shared_mutex> lock(writer.mutex);
  if (writer.handle > 0) return Status::Ok();
  return CreateWriter(topic, writer.handle);
}

dds_entity_t CycloneDdsTransport::Impl::Writer(Topic topic) {
  TopicWriter& writer = writers[static_cast<size_t>(topic)];
  std::shared_lock<std::shared_mutex> lock(writer.mutex);
  return writer.handle;
}

Status CycloneDdsTransport::Impl::StartReader(dds_entity_t reader,
                                              ReaderThread::Handler handler) {
  Result<std::unique_ptr<ReaderThread>> thread =
      ReaderThread::Start(this, participant->handle(), reader, std::move(handler));
  if (!thread.ok()) return thread.status();
  std::lock_guard<std::mutex> lock(readers_mutex);
  reader_threads.push_back(std::move(*thread));
  return Status::Ok();
}

Result<CycloneDdsTransport::Impl::ClientEndpoints*> CycloneDdsTransport::Impl::EnsureClient(
    Service service) {
  std::lock_guard<std::mutex> lock(clients_mutex);
  ClientEndpoints& endpoints = clients[static_cast<size_t>(service)];
  if (endpoints.client != nullptr) return &endpoints;
  Status created = ForServiceType(service, [&](auto type) {
    using CoreRequest = typename decltype(type)::type;
    using CoreReply = ReplyOf<CoreRequest>;
    const QosClass qos = QosClass::kRequestReply;
    Result<dds_entity_t> writer =
        participant->CreateWriter(ServiceRequestTopicName(service), DescriptorOf<CoreRequest>(),
                                  WriterQos(qos, options.ingest_history_limit).get());
    if (!writer.ok()) return writer.status();
    Result<dds_entity_t> reader =
        participant->CreateReader(ServiceReplyTopicName(service), DescriptorOf<CoreReply>(),
                                  ReaderQos(qos, options.ingest_history_limit).get());
    if (!reader.ok()) return reader.status();
    endpoints.request_writer = *writer;
    endpoints.reply_reader = *reader;
    endpoints.client = std::make_unique<ServiceClient>(ServiceShortName(service), [&endpoints] {
      dds_publication_matched_status_t publication;
      dds_subscription_matched_status_t subscription;
      return dds_get_publication_matched_status(endpoints.request_writer, &publication) ==
                 DDS_RETCODE_OK &&
             publication.current_count > 0 &&
             dds_get_subscription_matched_status(endpoints.reply_reader, &subscription) ==
                 DDS_RETCODE_OK &&
             subscription.current_count > 0;
    });
    // Every client's replies reach every reader of the topic; keep only this client's.
    return StartReader(*reader, [receiver = endpoints.client.get(), id = client_id](
                                    const void* sample) {
      const auto& wire = *static_cast<const WireOf<CoreReply>*>(sample);
      const Correlation correlation = CorrelationOf(wire.header);
      if (correlation.client_id != id) return;
      CoreReply reply;
      if (Status read = FromWire(wire, reply); !read.ok()) {
        receiver->OnReply(correlation.sequence_number,
                          Internal("reply could not be read: " + read.message()));
        return;
      }
      receiver->OnReply(correlation.sequence_number,
                        Reply(std::in_place_type<CoreReply>, std::move(reply)));
    });
  });
  if (!created.ok()) return created;
  return &endpoints;
}

Status CycloneDdsTransport::Impl::StartSubscription(Topic topic,
                                                    std::function<void(TopicMessage)> handler) {
  return ForTopicType(topic, [&](auto type) {
    using Core = typename decltype(type)::type;
    Result<dds_entity_t> reader =
        participant->CreateReader(TopicName(topic), DescriptorOf<Core>(),
                                  ReaderQos(QosClassOf(topic), options.ingest_history_limit).get());
    if (!reader.ok()) return reader.status();
    return StartReader(*reader, [handler = std::move(handler),
                                 dropped = &dropped[static_cast<size_t>(topic)]](const void* sample) {
      Core core;
      if (!FromWire(*static_cast<const WireOf<Core>*>(sample), core).ok()) {
        dropped->fetch_add(1);
        return;
      }
      handler(TopicMessage(std::in_place_type<Core>, std::move(core)));
    });
  });
}

Status CycloneDdsTransport::Impl::StartServer(Service service,
                                              std::function<Reply(const Request&)> handler) {
  return ForServiceType(service, [&](auto type) {
    using CoreRequest = typename decltype(type)::type;
    using CoreReply = ReplyOf<CoreRequest>;
    const QosClass qos = QosClass::kRequestReply;
    Result<dds_entity_t> writer =
        participant->CreateWriter(ServiceReplyTopicName(service), DescriptorOf<CoreReply>(),
                                  WriterQos(qos, options.ingest_history_limit).get());
    if (!writer.ok()) return writer.status();
    Result<dds_entity_t> reader =
        participant->CreateReader(ServiceRequestTopicName(service), DescriptorOf<CoreRequest>(),
                                  ReaderQos(qos, options.ingest_history_limit).get());
    if (!reader.ok()) return reader.status();
    // Shared, not copied: std::function needs a copyable callable. Used by one thread only.
    auto answered = std::make_shared<ReplyCache<CoreReply>>();
    return StartReader(*reader, [handler = std::move(handler), writer = *writer, answered,
                                 topic = ServiceReplyTopicName(service)](const void* sample) {
      const auto& wire = *static_cast<const WireOf<CoreRequest>*>(sample);
      // A re-sent request whose first reply went out already gets that reply again: the first
      // one may have been lost to a match still under way, and the handler need not run twice.
      const Correlation correlation = CorrelationOf(wire.header);
      if (const CoreReply* cached = answered->Find(correlation)) {
        WriteReply(writer, *cached, correlation, topic);
        return;
      }
      CoreReply reply = Answer<CoreRequest>(wire, handler);
      // A refused reply is not retried here: the caller re-sends its request.
      if (WriteReply(writer, reply, correlation, topic).ok()) {
        answered->Insert(correlation, std::move(reply));
      }
    });
  });
}

Result<std::unique_ptr<CycloneDdsTransport>> CycloneDdsTransport::Create(
    const TransportOptions& options) {
  if (Status valid = options.Validate(); !valid.ok()) return valid;
  Result<std::unique_ptr<Participant>> participant = Participant::Create(options);
  if (!participant.ok()) return participant.status();
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->client_id = "cyclonedds-" + (*participant)->guid();
  impl->participant = std::move(*participant);
  return std::unique_ptr<CycloneDdsTransport>(new CycloneDdsTransport(std::move(impl)));
}

CycloneDdsTransport::CycloneDdsTransport(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

CycloneDdsTransport::~CycloneDdsTransport() {
  assert(ReaderThread::CurrentOwner() != impl_.get() && "a handler destroyed its own transport");
  {
    std::lock_guard<std::mutex> lock(impl_->readers_mutex);
    for (auto& thread : impl_->reader_threads) thread->Stop();
  }
  // Readers and writers go with the participant; the clients the reply threads fed go after it.
  impl_->participant.reset();
}

Status CycloneDdsTransport::Publish(const TopicMessage& message) {
  const Topic topic = TopicOf(message);
  return std::visit(
      [&](const auto& core) {
        using Core = std::decay_t<decltype(core)>;
        WireOf<Core> wire{};
        WireBuffers buffers;
        if (Status converted = ToWire(core, wire, buffers); !converted.ok()) return converted;
        if (Status advertised = impl_->EnsureWriter(topic); !advertised.ok()) return advertised;
        Impl::TopicWriter& writer = impl_->writers[static_cast<size_t>(topic)];
        std::shared_lock<std::shared_mutex> lock(writer.mutex);
        return WriteSample(writer.handle, &wire, TopicName(topic));
      },
      message);
}

Status CycloneDdsTransport::Advertise(Topic topic) { return impl_->EnsureWriter(topic); }

Status CycloneDdsTransport::Subscribe(Topic topic, std::function<void(TopicMessage)> handler) {
  return impl_->StartOnce(impl_->subscribed[static_cast<size_t>(topic)],
                          "a handler is already subscribed to " + TopicName(topic), [&] {
                            return impl_->StartSubscription(topic, std::move(handler));
                          });
}

Status CycloneDdsTransport::ReleaseHistory(Topic topic) {
  Impl::TopicWriter& writer = impl_->writers[static_cast<size_t>(topic)];
  std::unique_lock<std::shared_mutex> lock(writer.mutex);
  if (writer.handle <= 0) return Status::Ok();  // nothing was ever written
  return impl_->ReplaceWriter(topic, writer);
}

Result<bool> CycloneDdsTransport::ReleaseDeliveredHistory(Topic topic, std::chrono::milliseconds max_wait) {
  Impl::TopicWriter& writer = impl_->writers[static_cast<size_t>(topic)];
  // Held alone, so no sample is written between the acknowledgement check and the release.
  std::unique_lock<std::shared_mutex> lock(writer.mutex);
  if (writer.handle <= 0) return false;  // nothing was ever written
  // With no reader matched the wait below succeeds at once, yet a restarted service still needs
  // every sample: TRANSIENT_LOCAL keeps them for it.
  if (MatchedReadersOf(writer.handle) == 0) return false;
  const dds_return_t acked = dds_wait_for_acks(writer.handle, DDS_MSECS(max_wait.count()));
  if (acked == DDS_RETCODE_TIMEOUT) return false;
  if (acked != DDS_RETCODE_OK) {
    return CycloneError("Cyclone DDS could not wait for the acknowledgements of " + TopicName(topic), acked);
  }
  if (Status replaced = impl_->ReplaceWriter(topic, writer); !replaced.ok()) return replaced;
  return true;
}

Status CycloneDdsTransport::Impl::ReplaceWriter(Topic topic, TopicWriter& writer) {
  // Cyclone has no clear_history, and unregistering the (single) instance, which does drop the
  // transient-local history, makes a Fast DDS reader stop acknowledging that writer now and then
  // (measured: a Cyclone robot's writes blocked for over 30 s against a Fast DDS daemon). A fresh
  // writer has an empty history; the old one lingers until its last samples are acknowledged.
  dds_entity_t fresh = 0;
  if (Status created = CreateWriter(topic, fresh); !created.ok()) return created;
  const dds_entity_t old = std::exchange(writer.handle, fresh);
  if (dds_return_t code = dds_delete(old); code != DDS_RETCODE_OK) {
    return CycloneError("Cyclone DDS could not delete the old writer of " + TopicName(topic), code);
  }
  return Status::Ok();
}

Status CycloneDdsTransport::Serve(Service service, std::function<Reply(const Request&)> handler) {
  return impl_->StartOnce(impl_->served[static_cast<size_t>(service)],
                          "a handler already serves " + ServiceShortName(service),
                          [&] { return impl_->StartServer(service, std::move(handler)); });
}

Result<Reply> CycloneDdsTransport::Call(const Request& request,
                                        std::chrono::milliseconds timeout) {
  const Service service = ServiceOf(request);
  Result<Impl::ClientEndpoints*> endpoints = impl_->EnsureClient(service);
  if (!endpoints.ok()) return endpoints.status();
  ServiceClient& client = *(*endpoints)->client;
  const dds_entity_t writer = (*endpoints)->request_writer;
  return std::visit(
      [&](const auto& core) -> Result<Reply> {
        using CoreRequest = std::decay_t<decltype(core)>;
        const uint64_t sequence = client.NextSequence();
        WireOf<CoreRequest> wire{};
        WireBuffers buffers;
        if (Status converted =
                ToWire(core, Correlation{impl_->client_id, sequence}, wire, buffers);
            !converted.ok()) {
          return converted;
        }
        const std::string topic = ServiceRequestTopicName(service);
        return client.Call(
            sequence, [&] { return WriteSample(writer, &wire, topic); }, timeout);
      },
      request);
}

int CycloneDdsTransport::MatchedReaders(Topic topic) {
  const dds_entity_t writer = impl_->Writer(topic);
  return writer <= 0 ? 0 : MatchedReadersOf(writer);
}

uint64_t CycloneDdsTransport::DroppedSamples(Topic topic) const {
  return impl_->dropped[static_cast<size_t>(topic)].load();
}

const std::string& CycloneDdsTransport::client_id() const { return impl_->client_id; }

}  // namespace placegraph::transport::cyclonedds
