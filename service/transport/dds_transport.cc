#include "service/transport/dds_transport.h"

#include <cassert>
#include <type_traits>
#include <utility>
#include <variant>

#include "service/transport/endpoint_qos.h"
#include "service/transport/message_dispatch.h"
#include "service/transport/reply_cache.h"
#include "service/transport/robot_identity.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::transport {
namespace {

template <typename Variant>
Status CheckBoundsOf(const Variant& message) {
  return std::visit([](const auto& value) { return CheckWireBounds(value); }, message);
}

// The server side of one request: check what the copy could not, run the handler, check the
// reply fits the IDL. Every failure becomes an error reply, so the caller always hears back.
template <typename CoreRequest>
ReplyOf<CoreRequest> Answer(CoreRequest request,
                            const std::function<Reply(const Request&)>& handler) {
  using CoreReply = ReplyOf<CoreRequest>;
  CoreReply failed;
  if (Status read = CheckWireEnums(request); !read.ok()) {
    failed.status = InvalidArgument("request could not be read: " + read.message());
    return failed;
  }
  Reply reply = handler(Request(std::in_place_type<CoreRequest>, std::move(request)));
  CoreReply* typed = std::get_if<CoreReply>(&reply);
  if (typed == nullptr) {
    failed.status = Internal("the handler answered with another service's reply");
    return failed;
  }
  if (Status fits = CheckWireBounds(*typed); !fits.ok()) {
    failed.status = Internal("reply does not fit the IDL: " + fits.message());
    return failed;
  }
  return std::move(*typed);
}

// Robots' topics: their samples name the robot, and a refused one gets a reject by reason.
template <typename Core>
inline constexpr bool kFromRobot =
    std::is_same_v<Core, core::Keyframe> || std::is_same_v<Core, core::DetectionSet> ||
    std::is_same_v<Core, core::Scan> || std::is_same_v<Core, core::LoopClosure> ||
    std::is_same_v<Core, core::EdgeStateReport> || std::is_same_v<Core, core::CategoryVector>;

uint64_t SampleIdOf(const core::Keyframe& m) { return m.keyframe_id; }
uint64_t SampleIdOf(const core::DetectionSet& m) { return m.keyframe_id; }
uint64_t SampleIdOf(const core::Scan& m) { return m.scan_id; }
uint64_t SampleIdOf(const core::LoopClosure& m) { return m.keyframe_id; }
uint64_t SampleIdOf(const core::EdgeStateReport& m) { return m.edge_id; }
uint64_t SampleIdOf(const core::CategoryVector& m) { return m.keyframe_id; }

// The robots' topics and the sample kind a reject of one of their samples names.
constexpr std::pair<Topic, core::SampleKind> kRobotTopics[] = {
    {Topic::kKeyframes, core::SampleKind::kKeyframe},
    {Topic::kDetections, core::SampleKind::kDetections},
    {Topic::kScans, core::SampleKind::kScan},
    {Topic::kLoopClosures, core::SampleKind::kLoopClosure},
    {Topic::kEdgeStates, core::SampleKind::kEdgeState},
    {Topic::kCategoryVectors, core::SampleKind::kCategoryVector}};

core::SampleKind RobotSampleKind(Topic topic) {
  for (const auto& [robot_topic, kind] : kRobotTopics) {
    if (robot_topic == topic) return kind;
  }
  assert(false && "not a robot topic");
  return core::SampleKind::kKeyframe;
}

// How long a sample waits for its writer's discovery data (Fast DDS may deliver first).
constexpr std::chrono::milliseconds kDiscoveryWait{2000};

}  // namespace

std::string ServiceShortName(Service service) {
  std::string name = ServiceRequestTopicName(service);
  name.erase(name.rfind('/'));
  return name.substr(name.rfind('/') + 1);
}

DdsTransport::DdsTransport(std::unique_ptr<ParticipantInterface> participant,
                           const TransportOptions& options)
    : participant_(std::move(participant)), options_(options) {
  participant_->SetUndecodableCallback(
      [this](const std::string& topic_name, const std::string& writer, const std::string& what) {
        OnUndecodable(topic_name, writer, what);
      });
}

void DdsTransport::OnUndecodable(const std::string& topic_name, const std::string& writer,
                                 const std::string& what) {
  for (const auto& [topic, kind] : kRobotTopics) {
    if (TopicName(topic) != topic_name) continue;
    dropped_[static_cast<size_t>(topic)].fetch_add(1);
    std::function<void(core::UndecodableSample)> handler;
    {
      std::lock_guard<std::mutex> lock(readers_mutex_);
      handler = undecodable_handler_;
    }
    if (!handler) return;
    auto [map_id, robot_id] = writers_by_guid_.Find(writer);
    handler(core::UndecodableSample{kind, writer, std::move(map_id), std::move(robot_id), what});
    return;
  }
}

Status DdsTransport::SubscribeUndecodable(std::function<void(core::UndecodableSample)> handler) {
  std::lock_guard<std::mutex> lock(readers_mutex_);
  if (undecodable_handler_) return FailedPrecondition("a handler already takes undecodable samples");
  undecodable_handler_ = std::move(handler);
  return Status::Ok();
}

Status DdsTransport::SubscribeIdentityMismatch(
    std::function<void(core::IdentityMismatch)> handler) {
  std::lock_guard<std::mutex> lock(readers_mutex_);
  if (mismatch_handler_) return FailedPrecondition("a handler already takes identity mismatches");
  mismatch_handler_ = std::move(handler);
  return Status::Ok();
}

template <typename Core>
bool DdsTransport::AuthenticatedAs(const Core& core, Topic topic, const std::string& writer) {
  if (!options_.security.enabled()) return true;
  std::optional<std::string> wrong =
      WrongIdentity(participant_->PartitionsOf(writer, kDiscoveryWait), core.robot_id);
  if (!wrong) return true;
  dropped_[static_cast<size_t>(topic)].fetch_add(1);
  std::function<void(core::IdentityMismatch)> handler;
  {
    std::lock_guard<std::mutex> lock(readers_mutex_);
    handler = mismatch_handler_;
  }
  if (handler) {
    handler(core::IdentityMismatch{RobotSampleKind(topic), writer, core.map_id,
                                   core.robot_id, SampleIdOf(core), std::move(*wrong)});
  }
  return false;
}

DdsTransport::~DdsTransport() {
  assert(!participant_->InCallback() && "a handler destroyed its own transport");
  // Callbacks stop and every entity goes with the participant; the handlers, caches and clients
  // the callbacks used are destroyed after it.
  participant_.reset();
}

Status DdsTransport::RefuseInCallback(const std::string& what, const std::string& advice) const {
  const std::string_view why = participant_->CallbackRestriction();
  if (why.empty() || !participant_->InCallback()) return Status::Ok();
  return FailedPrecondition("cannot " + what + " from a handler of the same transport (" +
                            std::string(why) + ")" + advice);
}

EndpointSpec DdsTransport::TopicSpec(Topic topic, bool writer) const {
  EndpointSpec spec{TopicName(topic), WireIndexOf(topic),
                    QosOf(QosClassOf(topic), options_.ingest_history_limit)};
  if (spec.qos.qos_class == QosClass::kIngest) {
    spec.qos.partition = IngestPartition(options_.security, writer);
  }
  return spec;
}

EndpointSpec DdsTransport::ServiceSpec(std::string topic_name, size_t wire_type) const {
  return {std::move(topic_name), wire_type,
          QosOf(QosClass::kRequestReply, options_.ingest_history_limit)};
}

Status DdsTransport::EnsureWriter(Topic topic) {
  TopicWriter& slot = writers_[static_cast<size_t>(topic)];
  {
    std::shared_lock<std::shared_mutex> lock(slot.mutex);
    if (slot.writer != nullptr) return Status::Ok();
  }
  std::unique_lock<std::shared_mutex> lock(slot.mutex);
  if (slot.writer != nullptr) return Status::Ok();
  if (Status refused = RefuseInCallback("start publishing on " + TopicName(topic),
                                        "; Advertise it beforehand");
      !refused.ok()) {
    return refused;
  }
  Result<std::unique_ptr<WriterInterface>> writer = participant_->CreateWriter(TopicSpec(topic, true));
  if (!writer.ok()) return writer.status();
  slot.writer = std::move(*writer);
  return Status::Ok();
}

void DdsTransport::Keep(std::unique_ptr<ReaderInterface> reader) {
  std::lock_guard<std::mutex> lock(readers_mutex_);
  readers_.push_back(std::move(reader));
}

Status DdsTransport::StartOnce(bool& slot, const std::string& refusal,
                               const std::function<Status()>& start) {
  {
    std::lock_guard<std::mutex> lock(readers_mutex_);
    if (slot) return FailedPrecondition(refusal);
    slot = true;
  }
  Status started = start();
  if (!started.ok()) {
    std::lock_guard<std::mutex> lock(readers_mutex_);
    slot = false;
  }
  return started;
}

Status DdsTransport::Publish(const TopicMessage& message) {
  if (Status bounds = CheckBoundsOf(message); !bounds.ok()) return bounds;
  const Topic topic = TopicOf(message);
  if (Status advertised = EnsureWriter(topic); !advertised.ok()) return advertised;
  TopicWriter& slot = writers_[static_cast<size_t>(topic)];
  std::shared_lock<std::shared_mutex> lock(slot.mutex);
  return slot.writer->Write(RefOf(message), Correlation{});
}

Status DdsTransport::Advertise(Topic topic) { return EnsureWriter(topic); }

Status DdsTransport::Subscribe(Topic topic, std::function<void(TopicMessage)> handler) {
  if (Status refused = RefuseInCallback("subscribe"); !refused.ok()) return refused;
  const size_t index = static_cast<size_t>(topic);
  return StartOnce(subscribed_[index], "a handler is already subscribed to " + TopicName(topic),
                   [&] {
    return ForTopicType(topic, [&](auto type) -> Status {
      using Core = typename decltype(type)::type;
      Result<std::unique_ptr<ReaderInterface>> reader = participant_->CreateReader(
          TopicSpec(topic, false), [this, topic, handler = std::move(handler), dropped = &dropped_[index]](
                                WireMessage message, const Correlation&, const std::string& writer) {
            Core& core = std::get<Core>(message);
            if constexpr (kFromRobot<Core>) {
              writers_by_guid_.Record(writer, core.map_id, core.robot_id);
              if (!AuthenticatedAs(core, topic, writer)) return;
            } else if (!CheckWireEnums(core).ok()) {
              dropped->fetch_add(1);
              return;
            }
            handler(TopicMessage(std::in_place_type<Core>, std::move(core)));
          });
      if (!reader.ok()) return reader.status();
      Keep(std::move(*reader));
      return Status::Ok();
    });
  });
}

Status DdsTransport::ReleaseHistory(Topic topic) {
  TopicWriter& slot = writers_[static_cast<size_t>(topic)];
  std::unique_lock<std::shared_mutex> lock(slot.mutex);
  if (slot.writer == nullptr) return Status::Ok();  // nothing was ever written
  return slot.writer->ClearHistory();
}

Result<bool> DdsTransport::ReleaseDeliveredHistory(Topic topic,
                                                   std::chrono::milliseconds max_wait) {
  TopicWriter& slot = writers_[static_cast<size_t>(topic)];
  // Held alone, so no sample is written between the acknowledgement check and the release.
  std::unique_lock<std::shared_mutex> lock(slot.mutex);
  if (slot.writer == nullptr) return false;  // nothing was ever written
  // With no reader matched the wait below succeeds at once, yet a restarted service still needs
  // every sample: TRANSIENT_LOCAL keeps them for it.
  if (slot.writer->MatchedReaders() == 0) return false;
  Result<bool> acknowledged = slot.writer->WaitForAcknowledgments(max_wait);
  if (!acknowledged.ok() || !*acknowledged) return acknowledged;
  if (Status cleared = slot.writer->ClearHistory(); !cleared.ok()) return cleared;
  return true;
}

Status DdsTransport::Serve(Service service, std::function<Reply(const Request&)> handler) {
  if (Status refused = RefuseInCallback("start serving"); !refused.ok()) return refused;
  return StartOnce(served_[static_cast<size_t>(service)],
                   "a handler already serves " + ServiceShortName(service),
                   [&] { return StartServer(service, std::move(handler)); });
}

Status DdsTransport::StartServer(Service service, std::function<Reply(const Request&)> handler) {
  return ForServiceType(service, [&](auto type) -> Status {
    using CoreRequest = typename decltype(type)::type;
    using CoreReply = ReplyOf<CoreRequest>;
    Result<std::unique_ptr<WriterInterface>> writer = participant_->CreateWriter(
        ServiceSpec(ServiceReplyTopicName(service), ReplyWireIndex(service)));
    if (!writer.ok()) return writer.status();
    // Shared, not copied: std::function needs a copyable callable. Used by one callback only.
    std::shared_ptr<WriterInterface> replies = std::move(*writer);
    auto answered = std::make_shared<ReplyCache<CoreReply>>();
    Result<std::unique_ptr<ReaderInterface>> reader = participant_->CreateReader(
        ServiceSpec(ServiceRequestTopicName(service), RequestWireIndex(service)),
        [handler = std::move(handler), replies, answered](
            WireMessage message, Correlation correlation, const std::string&) {
          // A re-sent request whose first reply went out already gets that reply again: the
          // first one may have been lost to a match still under way, and the handler need not
          // run twice.
          if (const CoreReply* cached = answered->Find(correlation)) {
            replies->Write(cached, correlation);
            return;
          }
          CoreReply reply = Answer(std::get<CoreRequest>(std::move(message)), handler);
          // A refused reply is not retried here: the caller re-sends its request.
          if (replies->Write(&reply, correlation).ok()) {
            answered->Insert(std::move(correlation), std::move(reply));
          }
        });
    if (!reader.ok()) return reader.status();
    Keep(std::move(*reader));
    return Status::Ok();
  });
}

Result<DdsTransport::ClientEndpoints*> DdsTransport::EnsureClient(Service service) {
  std::lock_guard<std::mutex> lock(clients_mutex_);
  ClientEndpoints& endpoints = clients_[static_cast<size_t>(service)];
  if (endpoints.client != nullptr) return &endpoints;
  Status created = ForServiceType(service, [&](auto type) -> Status {
    using CoreReply = ReplyOf<typename decltype(type)::type>;
    Result<std::unique_ptr<WriterInterface>> writer = participant_->CreateWriter(
        ServiceSpec(ServiceRequestTopicName(service), RequestWireIndex(service)));
    if (!writer.ok()) return writer.status();
    endpoints.request_writer = std::move(*writer);
    auto client = std::make_unique<ServiceClient>(ServiceShortName(service), [&endpoints] {
      return endpoints.request_writer->MatchedReaders() > 0 &&
             endpoints.reply_reader->MatchedWriters() > 0;
    });
    // Every client's replies reach every reader of the topic; keep only this client's.
    Result<std::unique_ptr<ReaderInterface>> reader = participant_->CreateReader(
        ServiceSpec(ServiceReplyTopicName(service), ReplyWireIndex(service)),
        [receiver = client.get(), id = client_id()](
            WireMessage message, const Correlation& correlation, const std::string&) {
          if (correlation.client_id != id) return;
          CoreReply& reply = std::get<CoreReply>(message);
          if (Status read = CheckWireEnums(reply); !read.ok()) {
            receiver->OnReply(correlation.sequence_number,
                              Internal("reply could not be read: " + read.message()));
            return;
          }
          receiver->OnReply(correlation.sequence_number,
                            Reply(std::in_place_type<CoreReply>, std::move(reply)));
        });
    if (!reader.ok()) return reader.status();
    endpoints.reply_reader = std::move(*reader);
    endpoints.client = std::move(client);
    return Status::Ok();
  });
  if (!created.ok()) return created;
  return &endpoints;
}

Result<Reply> DdsTransport::Call(const Request& request, std::chrono::milliseconds timeout) {
  const Service service = ServiceOf(request);
  // Where the vendor forbids it, the reply would arrive on the very thread that waits for it.
  if (Status refused = RefuseInCallback("Call " + ServiceShortName(service)); !refused.ok()) {
    return refused;
  }
  if (Status header = CheckWireBounds(Correlation{client_id()}); !header.ok()) return header;
  if (Status bounds = CheckBoundsOf(request); !bounds.ok()) return bounds;
  Result<ClientEndpoints*> endpoints = EnsureClient(service);
  if (!endpoints.ok()) return endpoints.status();
  ServiceClient& client = *(*endpoints)->client;
  WriterInterface& writer = *(*endpoints)->request_writer;
  const Correlation correlation{client_id(), client.NextSequence()};
  const WireMessageRef message = RefOf(request);
  return client.Call(
      correlation.sequence_number, [&] { return writer.Write(message, correlation); }, timeout);
}

int DdsTransport::MatchedReaders(Topic topic) {
  TopicWriter& slot = writers_[static_cast<size_t>(topic)];
  std::shared_lock<std::shared_mutex> lock(slot.mutex);
  return slot.writer == nullptr ? 0 : slot.writer->MatchedReaders();
}

uint64_t DdsTransport::DroppedSamples(Topic topic) const {
  return dropped_[static_cast<size_t>(topic)].load();
}

const std::string& DdsTransport::client_id() const { return participant_->client_id(); }

}  // namespace placegraph::transport
