#include "service/transport/fastdds/fastdds_transport.h"

#include <array>
#include <atomic>
#include <mutex>
#include <utility>
#include <variant>
#include <vector>

#include "service/transport/fastdds/conversions.h"
#include "service/transport/fastdds/endpoint_qos.h"
#include "service/transport/fastdds/participant.h"
#include "service/transport/fastdds/sample_listener.h"
#include "service/transport/fastdds/service_client.h"
#include "service/transport/fastdds/wire_types.h"

namespace placegraph::transport::fastdds {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

constexpr size_t kServiceCount = std::variant_size_v<Request>;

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

// "map_query" from "placegraph/v1/map_query/request".
std::string ServiceShortName(Service service) {
  std::string name = ServiceRequestTopicName(service);
  name.erase(name.rfind('/'));
  return name.substr(name.rfind('/') + 1);
}

// The server side of one request: read it, run the handler, make the wire reply echoing the
// request's correlation. Every failure becomes an error reply, so the caller always hears back.
template <typename CoreRequest>
WireOf<ReplyOf<CoreRequest>> Answer(const WireOf<CoreRequest>& wire,
                                    const std::function<Reply(const Request&)>& handler) {
  using CoreReply = ReplyOf<CoreRequest>;
  const Correlation correlation = CorrelationOf(wire.header());
  WireOf<CoreReply> out;
  CoreRequest request;
  if (Status read = FromWire(wire, request); !read.ok()) {
    ToWire(InvalidArgument("request could not be read: " + read.message()), correlation,
           out.header());
    return out;
  }
  const Reply reply = handler(Request(std::in_place_type<CoreRequest>, std::move(request)));
  const CoreReply* typed = std::get_if<CoreReply>(&reply);
  Status written = typed != nullptr ? ToWire(*typed, correlation, out)
                                    : Internal("the handler answered with another service's reply");
  if (!written.ok()) {
    out = WireOf<CoreReply>();
    ToWire(Internal("reply does not fit the IDL: " + written.message()), correlation, out.header());
  }
  return out;
}

}  // namespace

struct FastDdsTransport::Impl {
  struct ClientEndpoints {
    dds::DataWriter* request_writer = nullptr;
    dds::DataReader* reply_reader = nullptr;
    std::unique_ptr<ServiceClient> client;
  };

  // True inside a handler of this transport, where Fast DDS cannot create entities.
  bool InOwnHandler() const { return ClosableListener::CurrentOwner() == this; }
  Status EnsureWriter(Topic topic);
  dds::DataWriter* Writer(Topic topic);
  Result<ClientEndpoints*> EnsureClient(Service service);

  TransportOptions options;
  std::unique_ptr<Participant> participant;
  std::string client_id;
  std::array<std::atomic<uint64_t>, kTopicCount> dropped{};

  // Writers and readers have their own locks: a handler that publishes (creating a writer) must
  // not wait for a Subscribe that is busy creating a reader.
  std::mutex writers_mutex;
  std::array<dds::DataWriter*, kTopicCount> writers{};
  std::mutex readers_mutex;
  std::array<bool, kTopicCount> subscribed{};
  std::array<bool, kServiceCount> served{};
  std::vector<std::unique_ptr<ClosableListener>> listeners;  // every reader's, closed first
  std::mutex clients_mutex;
  std::array<ClientEndpoints, kServiceCount> clients{};
};

Status FastDdsTransport::Impl::EnsureWriter(Topic topic) {
  std::lock_guard<std::mutex> lock(writers_mutex);
  dds::DataWriter*& writer = writers[static_cast<size_t>(topic)];
  if (writer != nullptr) return Status::Ok();
  if (InOwnHandler()) {
    return FailedPrecondition("cannot start publishing on " + TopicName(topic) +
                              " from a handler of the same transport (Fast DDS 2.9 deadlocks "
                              "creating a writer on its receive thread); Advertise it beforehand");
  }
  return ForTopicType(topic, [&](auto type) {
    using Core = typename decltype(type)::type;
    Result<dds::DataWriter*> created =
        participant->CreateWriter(TopicName(topic), TypeSupportOf<Core>(),
                                  WriterQos(QosClassOf(topic), options.ingest_history_limit));
    if (!created.ok()) return created.status();
    writer = *created;
    return Status::Ok();
  });
}

dds::DataWriter* FastDdsTransport::Impl::Writer(Topic topic) {
  std::lock_guard<std::mutex> lock(writers_mutex);
  return writers[static_cast<size_t>(topic)];
}

Result<FastDdsTransport::Impl::ClientEndpoints*> FastDdsTransport::Impl::EnsureClient(
    Service service) {
  std::lock_guard<std::mutex> lock(clients_mutex);
  ClientEndpoints& endpoints = clients[static_cast<size_t>(service)];
  if (endpoints.client != nullptr) return &endpoints;
  Status created = ForServiceType(service, [&](auto type) {
    using CoreRequest = typename decltype(type)::type;
    using CoreReply = ReplyOf<CoreRequest>;
    Result<dds::DataWriter*> writer =
        participant->CreateWriter(ServiceRequestTopicName(service), TypeSupportOf<CoreRequest>(),
                                  WriterQos(QosClass::kRequestReply, options.ingest_history_limit));
    if (!writer.ok()) return writer.status();
    auto client = std::make_unique<ServiceClient>(ServiceShortName(service), [&endpoints] {
      dds::PublicationMatchedStatus publication;
      dds::SubscriptionMatchedStatus subscription;
      return endpoints.request_writer->get_publication_matched_status(publication) ==
                 ReturnCode_t::RETCODE_OK &&
             publication.current_count > 0 &&
             endpoints.reply_reader->get_subscription_matched_status(subscription) ==
                 ReturnCode_t::RETCODE_OK &&
             subscription.current_count > 0;
    });
    // Every client's replies reach every reader of the topic; keep only this client's.
    auto listener = std::make_unique<SampleListener<WireOf<CoreReply>>>(
        this, [receiver = client.get(), id = client_id](const WireOf<CoreReply>& wire) {
          const Correlation correlation = CorrelationOf(wire.header());
          if (correlation.client_id != id) return;
          CoreReply reply;
          Status read = FromWire(wire, reply);
          if (!read.ok()) {
            receiver->OnReply(correlation.sequence_number,
                              Internal("reply could not be read: " + read.message()));
            return;
          }
          receiver->OnReply(correlation.sequence_number,
                            Reply(std::in_place_type<CoreReply>, std::move(reply)));
        });
    Result<dds::DataReader*> reader = participant->CreateReader(
        ServiceReplyTopicName(service), TypeSupportOf<CoreReply>(),
        ReaderQos(QosClass::kRequestReply, options.ingest_history_limit), listener.get());
    if (!reader.ok()) return reader.status();
    endpoints.request_writer = *writer;
    endpoints.reply_reader = *reader;
    endpoints.client = std::move(client);
    std::lock_guard<std::mutex> readers_lock(readers_mutex);
    listeners.push_back(std::move(listener));
    return Status::Ok();
  });
  if (!created.ok()) return created;
  return &endpoints;
}

Result<std::unique_ptr<FastDdsTransport>> FastDdsTransport::Create(
    const TransportOptions& options) {
  if (Status valid = options.Validate(); !valid.ok()) return valid;
  Result<std::unique_ptr<Participant>> participant = Participant::Create(options);
  if (!participant.ok()) return participant.status();
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->client_id = "fastdds-" + (*participant)->guid_prefix();
  impl->participant = std::move(*participant);
  return std::unique_ptr<FastDdsTransport>(new FastDdsTransport(std::move(impl)));
}

FastDdsTransport::FastDdsTransport(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

FastDdsTransport::~FastDdsTransport() {
  {
    std::lock_guard<std::mutex> lock(impl_->readers_mutex);
    for (auto& listener : impl_->listeners) listener->Close();
  }
  // Readers and writers go with the participant; the listeners and clients they point to are
  // destroyed after it, with impl_.
  impl_->participant.reset();
}

Status FastDdsTransport::Publish(const TopicMessage& message) {
  const Topic topic = TopicOf(message);
  return std::visit(
      [&](const auto& core) {
        using Core = std::decay_t<decltype(core)>;
        WireOf<Core> wire;
        if (Status converted = ToWire(core, wire); !converted.ok()) return converted;
        if (Status advertised = impl_->EnsureWriter(topic); !advertised.ok()) return advertised;
        return WriteSample(impl_->Writer(topic), &wire, TopicName(topic));
      },
      message);
}

Status FastDdsTransport::Advertise(Topic topic) { return impl_->EnsureWriter(topic); }

Status FastDdsTransport::Subscribe(Topic topic, std::function<void(TopicMessage)> handler) {
  if (impl_->InOwnHandler()) {
    return FailedPrecondition("cannot subscribe from a handler of the same transport");
  }
  std::lock_guard<std::mutex> lock(impl_->readers_mutex);
  const size_t index = static_cast<size_t>(topic);
  if (impl_->subscribed[index]) {
    return FailedPrecondition("a handler is already subscribed to " + TopicName(topic));
  }
  return ForTopicType(topic, [&](auto type) {
    using Core = typename decltype(type)::type;
    auto listener = std::make_unique<SampleListener<WireOf<Core>>>(
        impl_.get(),
        [handler = std::move(handler), dropped = &impl_->dropped[index]](const WireOf<Core>& wire) {
          Core core;
          if (!FromWire(wire, core).ok()) {
            dropped->fetch_add(1);
            return;
          }
          handler(TopicMessage(std::in_place_type<Core>, std::move(core)));
        });
    Result<dds::DataReader*> reader = impl_->participant->CreateReader(
        TopicName(topic), TypeSupportOf<Core>(),
        ReaderQos(QosClassOf(topic), impl_->options.ingest_history_limit), listener.get());
    if (!reader.ok()) return reader.status();
    impl_->subscribed[index] = true;
    impl_->listeners.push_back(std::move(listener));
    return Status::Ok();
  });
}

Status FastDdsTransport::ReleaseHistory(Topic topic) {
  dds::DataWriter* writer = impl_->Writer(topic);
  if (writer == nullptr) return Status::Ok();  // nothing was ever written
  size_t removed = 0;
  if (writer->clear_history(&removed) != ReturnCode_t::RETCODE_OK) {
    return Unavailable("Fast DDS could not clear the history of " + TopicName(topic));
  }
  return Status::Ok();
}

Result<bool> FastDdsTransport::ReleaseDeliveredHistory(Topic topic, std::chrono::milliseconds max_wait) {
  dds::DataWriter* writer = impl_->Writer(topic);
  if (writer == nullptr) return false;  // nothing was ever written
  // With no reader matched the wait below succeeds at once, yet a restarted service still needs
  // every sample: TRANSIENT_LOCAL keeps them for it.
  if (MatchedReaders(topic) == 0) return false;
  const eprosima::fastrtps::Duration_t wait(std::chrono::duration<long double>(max_wait).count());
  // RETCODE_ERROR (Fast DDS's answer on timeout too): some sample is not acknowledged yet.
  if (writer->wait_for_acknowledgments(wait) != ReturnCode_t::RETCODE_OK) return false;
  size_t removed = 0;
  if (writer->clear_history(&removed) != ReturnCode_t::RETCODE_OK) {
    return Unavailable("Fast DDS could not clear the history of " + TopicName(topic));
  }
  return true;
}

Status FastDdsTransport::Serve(Service service, std::function<Reply(const Request&)> handler) {
  if (impl_->InOwnHandler()) {
    return FailedPrecondition("cannot start serving from a handler of the same transport");
  }
  std::lock_guard<std::mutex> lock(impl_->readers_mutex);
  const size_t index = static_cast<size_t>(service);
  if (impl_->served[index]) {
    return FailedPrecondition("a handler already serves " + ServiceShortName(service));
  }
  return ForServiceType(service, [&](auto type) {
    using CoreRequest = typename decltype(type)::type;
    using CoreReply = ReplyOf<CoreRequest>;
    Result<dds::DataWriter*> writer = impl_->participant->CreateWriter(
        ServiceReplyTopicName(service), TypeSupportOf<CoreReply>(),
        WriterQos(QosClass::kRequestReply, impl_->options.ingest_history_limit));
    if (!writer.ok()) return writer.status();
    // Shared, not copied: std::function needs a copyable callable.
    auto answered = std::make_shared<ReplyCache<WireOf<CoreReply>>>();
    auto listener = std::make_unique<SampleListener<WireOf<CoreRequest>>>(
        impl_.get(), [handler = std::move(handler), writer = *writer, answered,
                      topic = ServiceReplyTopicName(service)](const WireOf<CoreRequest>& wire) {
          // A re-sent request whose first reply went out already gets that reply again: the
          // first one may have been lost to a match still under way, and the handler need not
          // run twice.
          const Correlation correlation = CorrelationOf(wire.header());
          if (const WireOf<CoreReply>* cached = answered->Find(correlation)) {
            WriteSample(writer, cached, topic);
            return;
          }
          WireOf<CoreReply> reply = Answer<CoreRequest>(wire, handler);
          // A refused reply is not retried here: the caller re-sends its request.
          if (WriteSample(writer, &reply, topic).ok()) {
            answered->Insert(correlation, std::move(reply));
          }
        });
    Result<dds::DataReader*> reader = impl_->participant->CreateReader(
        ServiceRequestTopicName(service), TypeSupportOf<CoreRequest>(),
        ReaderQos(QosClass::kRequestReply, impl_->options.ingest_history_limit), listener.get());
    if (!reader.ok()) return reader.status();
    impl_->served[index] = true;
    impl_->listeners.push_back(std::move(listener));
    return Status::Ok();
  });
}

Result<Reply> FastDdsTransport::Call(const Request& request, std::chrono::milliseconds timeout) {
  const Service service = ServiceOf(request);
  if (impl_->InOwnHandler()) {
    // Its reply would arrive on the very thread that is waiting for it.
    return FailedPrecondition("cannot Call " + ServiceShortName(service) +
                              " from a handler of the same transport");
  }
  Result<Impl::ClientEndpoints*> endpoints = impl_->EnsureClient(service);
  if (!endpoints.ok()) return endpoints.status();
  ServiceClient& client = *(*endpoints)->client;
  dds::DataWriter* writer = (*endpoints)->request_writer;
  return std::visit(
      [&](const auto& core) -> Result<Reply> {
        using CoreRequest = std::decay_t<decltype(core)>;
        const uint64_t sequence = client.NextSequence();
        WireOf<CoreRequest> wire;
        if (Status converted = ToWire(core, Correlation{impl_->client_id, sequence}, wire);
            !converted.ok()) {
          return converted;
        }
        const std::string topic = ServiceRequestTopicName(service);
        return client.Call(
            sequence, [&] { return WriteSample(writer, &wire, topic); }, timeout);
      },
      request);
}

int FastDdsTransport::MatchedReaders(Topic topic) {
  dds::DataWriter* writer = impl_->Writer(topic);
  if (writer == nullptr) return 0;
  dds::PublicationMatchedStatus status;
  if (writer->get_publication_matched_status(status) != ReturnCode_t::RETCODE_OK) return 0;
  return status.current_count;
}

uint64_t FastDdsTransport::DroppedSamples(Topic topic) const {
  return impl_->dropped[static_cast<size_t>(topic)].load();
}

const std::string& FastDdsTransport::client_id() const { return impl_->client_id; }

}  // namespace placegraph::transport::fastdds
