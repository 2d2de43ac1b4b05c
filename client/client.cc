#include "client/client.h"

#include <algorithm>
#include <thread>

#include <utility>

namespace placegraph {
namespace {

template <typename ReplyT>
Result<ReplyT> UnpackReply(Result<transport::Reply> reply) {
  if (!reply.ok()) return reply.status();
  auto* typed = std::get_if<ReplyT>(&reply.value());
  if (typed == nullptr) return Internal("service answered with a reply of another type");
  if (!typed->status.ok()) return typed->status;
  return std::move(*typed);
}

}  // namespace

Status ClientOptions::Validate() const {
  if (domain_id < 0 || domain_id > 232) return InvalidArgument("domain_id must be in [0, 232]");
  if (request_timeout.count() <= 0) return InvalidArgument("request_timeout must be positive");
  return Status::Ok();
}

Result<std::unique_ptr<Client>> Client::Create(const ClientOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  transport::TransportOptions topts;
  topts.domain_id = options.domain_id;
  topts.require_loopback = options.require_loopback;
  topts.participant_name = options.participant_name;
  topts.security = options.security;
  auto created = transport::CreateTransport(options.vendor, topts);
  if (!created.ok()) return created.status();
  std::unique_ptr<Client> client(new Client(options, std::move(created).value()));
  if (!options.robot_feedback) return client;
  // Acks and rejects are VOLATILE: subscribe before anything is published so none is missed.
  Status s = client->transport_->Subscribe(transport::Topic::kAcks, [c = client.get()](auto m) {
    c->HandleAck(std::get<core::Ack>(m));
  });
  if (!s.ok()) return s;
  s = client->transport_->Subscribe(transport::Topic::kRejects, [c = client.get()](auto m) {
    c->HandleReject(std::get<core::Reject>(m));
  });
  if (!s.ok()) return s;
  return client;
}

Client::Client(ClientOptions options, std::unique_ptr<transport::TransportInterface> transport)
    : options_(std::move(options)), transport_(std::move(transport)) {}

Client::~Client() {
  {
    // unique_ptr::reset nulls transport_ before the transport joins its threads, so a late
    // ack must not reach ReleaseHistory through it any more.
    std::lock_guard<std::mutex> publish_lock(publish_mutex_);
    closing_ = true;
  }
  // The transport joins its threads before the callbacks' target (this) goes away.
  transport_.reset();
}

Status Client::PublishKeyframe(const core::Keyframe& keyframe) {
  std::lock_guard<std::mutex> publish_lock(publish_mutex_);
  ReleaseSettledHistory();
  Status s = transport_->Publish(keyframe);
  if (!s.ok()) return s;
  std::lock_guard<std::mutex> lock(mutex_);
  auto& last = last_published_[{keyframe.map_id, keyframe.robot_id}];
  last = std::max(last, keyframe.keyframe_id);
  unreleased_ += 1;
  return Status::Ok();
}

Status Client::PublishDetections(const core::DetectionSet& detections) {
  std::lock_guard<std::mutex> publish_lock(publish_mutex_);
  written_.insert(transport::Topic::kDetections);
  return transport_->Publish(detections);
}
Status Client::PublishScan(const core::Scan& scan) {
  std::lock_guard<std::mutex> publish_lock(publish_mutex_);
  written_.insert(transport::Topic::kScans);
  return transport_->Publish(scan);
}
Status Client::PublishLoopClosure(const core::LoopClosure& loop_closure) {
  std::lock_guard<std::mutex> publish_lock(publish_mutex_);
  written_.insert(transport::Topic::kLoopClosures);
  return transport_->Publish(loop_closure);
}

Status Client::PublishEdgeState(const core::EdgeStateReport& report) {
  std::lock_guard<std::mutex> publish_lock(publish_mutex_);
  written_.insert(transport::Topic::kEdgeStates);
  return transport_->Publish(report);
}

Status Client::PublishCategoryVector(const core::CategoryVector& vector) {
  std::lock_guard<std::mutex> publish_lock(publish_mutex_);
  written_.insert(transport::Topic::kCategoryVectors);
  return transport_->Publish(vector);
}

Status Client::WaitForDelivery(std::chrono::milliseconds timeout) {
  std::lock_guard<std::mutex> publish_lock(publish_mutex_);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  constexpr std::chrono::milliseconds kSlice{500};
  for (transport::Topic topic : written_) {
    while (true) {
      auto delivered = transport_->ReleaseDeliveredHistory(topic, kSlice);
      if (!delivered.ok()) return delivered.status();
      if (*delivered) {
        undelivered_.erase(topic);
        break;
      }
      if (std::chrono::steady_clock::now() >= deadline) {
        return Timeout(transport::TopicName(topic) + " not delivered to the service within " +
                       std::to_string(timeout.count()) + " ms");
      }
      // No reader matched (it returned at once): wait for the service to come back.
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  return Status::Ok();
}

uint64_t Client::LastAcked(const std::string& map_id, const std::string& robot_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = last_acked_.find({map_id, robot_id});
  return it == last_acked_.end() ? 0 : it->second;
}

size_t Client::UnsettledRobotsLocked() const {
  size_t unsettled = 0;
  for (const auto& [key, published] : last_published_) {
    auto acked = last_acked_.find(key);
    auto rejected = last_rejected_.find(key);
    const bool settled = (acked != last_acked_.end() && acked->second >= published) ||
                         (rejected != last_rejected_.end() && rejected->second >= published);
    if (!settled) ++unsettled;
  }
  return unsettled;
}

Status Client::WaitForAcks(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (acked_.wait_for(lock, timeout, [this] { return UnsettledRobotsLocked() == 0; })) {
    lock.unlock();
    std::lock_guard<std::mutex> publish_lock(publish_mutex_);
    ReleaseSettledHistory();
    return Status::Ok();
  }
  std::string detail;
  for (const auto& [key, published] : last_published_) {
    auto acked = last_acked_.find(key);
    detail += " " + key.second + "@" + key.first + ": published " + std::to_string(published) +
              ", acked " + std::to_string(acked == last_acked_.end() ? 0 : acked->second) + ";";
  }
  return Timeout(std::to_string(UnsettledRobotsLocked()) +
                 " robot(s) still have unacknowledged keyframes:" + detail);
}

std::vector<core::Reject> Client::Rejects() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rejects_;
}

void Client::OnAck(std::function<void(const core::Ack&)> callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  ack_callback_ = std::move(callback);
}

void Client::OnReject(std::function<void(const core::Reject&)> callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  reject_callback_ = std::move(callback);
}

Status Client::OnMapEvent(std::function<void(const core::MapEvent&)> callback) {
  return transport_->Subscribe(transport::Topic::kMapEvents,
                               [cb = std::move(callback)](transport::TopicMessage m) {
                                 cb(std::get<core::MapEvent>(m));
                               });
}

void Client::HandleAck(const core::Ack& ack) {
  std::function<void(const core::Ack&)> callback;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const RobotKey key{ack.map_id, ack.robot_id};
    // Acks for robots of other clients are ignored: every robot sees every ack.
    if (last_published_.count(key) == 0) return;
    auto& acked = last_acked_[key];
    acked = std::max(acked, ack.last_keyframe_id);
    callback = ack_callback_;
  }
  acked_.notify_all();
  if (callback) callback(ack);
}

void Client::ReleaseSettledHistory() {
  // On the robot's own thread, never in the ack callback: Fast DDS and Cyclone both advise
  // against blocking or calling back into the middleware from a listener, and a callback waiting
  // for a write in progress held up every later ack of the participant. The publish lock is held:
  // no keyframe can be written between the check and the release.
  if (closing_) return;
  // A busy machine may not have delivered within the last release's wait: try again for free.
  for (transport::Topic topic : std::set<transport::Topic>(undelivered_)) {
    ReleaseDelivered(topic, std::chrono::milliseconds(0));
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (unreleased_ < kReleaseEvery || UnsettledRobotsLocked() != 0) return;
    unreleased_ = 0;
  }
  transport_->ReleaseHistory(transport::Topic::kKeyframes);
  // The service acknowledges keyframes only. Kept, what came with them would fill a robot's
  // memory over months and be sent again, all of it, to every restarted service.
  for (transport::Topic topic :
       {transport::Topic::kDetections, transport::Topic::kScans, transport::Topic::kLoopClosures,
        transport::Topic::kEdgeStates, transport::Topic::kCategoryVectors}) {
    if (written_.count(topic)) ReleaseDelivered(topic, kDeliveryWait);
  }
}

void Client::ReleaseDelivered(transport::Topic topic, std::chrono::milliseconds max_wait) {
  Result<bool> released = transport_->ReleaseDeliveredHistory(topic, max_wait);
  if (released.ok() && *released) {
    undelivered_.erase(topic);
  } else {
    undelivered_.insert(topic);
  }
}

void Client::HandleReject(const core::Reject& reject) {
  std::function<void(const core::Reject&)> callback;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const RobotKey key{reject.map_id, reject.robot_id};
    if (reject.kind == core::SampleKind::kKeyframe && last_published_.count(key)) {
      auto& rejected = last_rejected_[key];
      rejected = std::max(rejected, reject.sample_id);
    }
    // Every reject on the topic is kept (bounded): tools and tests watch other robots too.
    if (rejects_.size() >= kMaxRejectsKept) rejects_.erase(rejects_.begin());
    rejects_.push_back(reject);
    callback = reject_callback_;
  }
  acked_.notify_all();
  if (callback) callback(reject);
}

Result<core::MapQueryReply> Client::MapQuery(const core::MapQueryRequest& request) {
  return UnpackReply<core::MapQueryReply>(transport_->Call(request, options_.request_timeout));
}

Result<core::MapQueryReply> Client::GetStatus() {
  core::MapQueryRequest request;
  request.kind = core::MapQueryKind::kStatus;
  return MapQuery(request);
}

Result<core::MapQueryReply> Client::ListMaps() {
  core::MapQueryRequest request;
  request.kind = core::MapQueryKind::kListMaps;
  return MapQuery(request);
}

Result<core::MapQueryReply> Client::CreateMap(const std::string& map_id, const core::MapCategories& categories) {
  core::MapQueryRequest request;
  request.kind = core::MapQueryKind::kCreateMap;
  request.map_id = map_id;
  request.categories = categories.names;
  request.category_prior = categories.prior;
  return MapQuery(request);
}

Result<core::MapQueryReply> Client::TailKeyframes(const std::string& map_id,
                                                  const std::string& robot_id, uint32_t limit, uint64_t before_id) {
  core::MapQueryRequest request;
  request.kind = core::MapQueryKind::kListKeyframes;
  request.map_id = map_id;
  request.robot_id = robot_id;
  request.limit = limit;
  request.entity_id = before_id;
  return MapQuery(request);
}

Result<core::MapQueryReply> Client::ListPlaces(const std::string& map_id, uint64_t after_id) {
  core::MapQueryRequest request;
  request.kind = core::MapQueryKind::kListPlaces;
  request.map_id = map_id;
  request.entity_id = after_id;
  return MapQuery(request);
}

Result<core::MapQueryReply> Client::GetPlace(const std::string& map_id, uint64_t place_id) {
  core::MapQueryRequest request;
  request.kind = core::MapQueryKind::kGetPlace;
  request.map_id = map_id;
  request.entity_id = place_id;
  return MapQuery(request);
}

Result<core::LocalizeReply> Client::Localize(const core::LocalizeRequest& request) {
  Result<transport::Reply> reply = transport_->Call(request, options_.request_timeout);
  if (!reply.ok()) return reply.status();
  auto* typed = std::get_if<core::LocalizeReply>(&reply.value());
  if (typed == nullptr) return Internal("service answered with a reply of another type");
  return std::move(*typed);
}

Result<core::RouteReply> Client::Route(const core::RouteRequest& request) {
  return UnpackReply<core::RouteReply>(transport_->Call(request, options_.request_timeout));
}

Result<core::JunctionsReply> Client::GetJunctions(const std::string& map_id) {
  return UnpackReply<core::JunctionsReply>(
      transport_->Call(core::JunctionsRequest{map_id}, options_.request_timeout));
}

Result<core::SnapshotReply> Client::GetSnapshotChunk(const core::SnapshotRequest& request) {
  return UnpackReply<core::SnapshotReply>(transport_->Call(request, options_.request_timeout));
}

Result<core::ImportReply> Client::SendImportChunk(const core::ImportRequest& request) {
  return UnpackReply<core::ImportReply>(transport_->Call(request, options_.request_timeout));
}

Result<core::ImportPriorReply> Client::ImportPrior(const core::ImportPriorRequest& request) {
  return UnpackReply<core::ImportPriorReply>(transport_->Call(request, options_.request_timeout));
}

Result<core::EdgeReply> Client::Edge(const core::EdgeRequest& request) {
  return UnpackReply<core::EdgeReply>(transport_->Call(request, options_.request_timeout));
}

Result<core::ConfigReply> Client::GetConfig() {
  return UnpackReply<core::ConfigReply>(
      transport_->Call(core::ConfigRequest{}, options_.request_timeout));
}

}  // namespace placegraph
