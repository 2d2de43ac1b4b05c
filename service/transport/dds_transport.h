// TransportInterface over any DDS vendor: writer-per-topic creation on first use, one handler per
// topic and per service, bounds and enum checks, request/reply serving and calling. Written once
// over ParticipantInterface; CreateTransport() pairs it with the participant of the chosen vendor.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_DDS_TRANSPORT_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_DDS_TRANSPORT_H_

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <vector>

#include "service/core/status.h"
#include "service/transport/participant_interface.h"
#include "service/transport/service_client.h"
#include "service/transport/transport_interface.h"
#include "service/transport/writer_directory.h"

namespace placegraph::transport {

class DdsTransport final : public TransportInterface {
 public:
  // Takes over `participant`; options.ingest_history_limit sizes the ingest writers.
  DdsTransport(std::unique_ptr<ParticipantInterface> participant, const TransportOptions& options);

  // Stops every handler (waiting for one in progress), then deletes all DDS entities. No other
  // method may run concurrently, nor may a handler destroy its own transport.
  ~DdsTransport() override;

  DdsTransport(const DdsTransport&) = delete;
  DdsTransport& operator=(const DdsTransport&) = delete;

  // Handlers run on the participant's threads and hold up later samples of their topic. Where
  // the vendor forbids it (participant CallbackRestriction(), Fast DDS), creating a writer or
  // reader, or a Call, from a handler of the same transport returns kFailedPrecondition: Advertise
  // the topics a handler publishes on beforehand.
  Status Publish(const TopicMessage& message) override;
  Status Advertise(Topic topic) override;
  Status Subscribe(Topic topic, std::function<void(TopicMessage)> handler) override;
  Status SubscribeUndecodable(std::function<void(core::UndecodableSample)> handler) override;
  Status SubscribeIdentityMismatch(std::function<void(core::IdentityMismatch)> handler) override;
  Status ReleaseHistory(Topic topic) override;
  Result<bool> ReleaseDeliveredHistory(Topic topic, std::chrono::milliseconds max_wait) override;
  // A request with an enum outside the IDL is answered with kInvalidArgument; a reply that does
  // not fit the IDL is replaced by a kInternal reply naming the broken bound.
  Status Serve(Service service, std::function<Reply(const Request&)> handler) override;
  Result<Reply> Call(const Request& request, std::chrono::milliseconds timeout) override;
  int MatchedReaders(Topic topic) override;

  // Samples received on `topic` and dropped because an enum value is outside the IDL's list (on
  // the ingest topics they go to the handler instead), or because they could not be decoded.
  // Thread-safe.
  uint64_t DroppedSamples(Topic topic) const;

  // This transport's id in RequestHeader.client_id (the participant's client_id()).
  const std::string& client_id() const;

 private:
  // A topic's writer. Writes share `mutex`; releasing the history holds it alone.
  struct TopicWriter {
    std::shared_mutex mutex;
    std::unique_ptr<WriterInterface> writer;  // null until created
  };
  struct ClientEndpoints {
    std::unique_ptr<WriterInterface> request_writer;
    std::unique_ptr<ReaderInterface> reply_reader;
    std::unique_ptr<ServiceClient> client;
  };

  // OK, or kFailedPrecondition "cannot <what> from a handler ..." when the vendor forbids it here.
  Status RefuseInCallback(const std::string& what, const std::string& advice = "") const;
  // The endpoint of `topic`; `writer` picks the ingest partition (robot_identity.h).
  EndpointSpec TopicSpec(Topic topic, bool writer) const;
  // With security: true when `core`'s robot_id is the robot its writer authenticated as; else
  // hands the sample to the identity-mismatch handler and returns false.
  template <typename Core>
  bool AuthenticatedAs(const Core& core, Topic topic, const std::string& writer);
  EndpointSpec ServiceSpec(std::string topic_name, size_t wire_type) const;
  Status EnsureWriter(Topic topic);
  Result<ClientEndpoints*> EnsureClient(Service service);
  Status StartServer(Service service, std::function<Reply(const Request&)> handler);
  void Keep(std::unique_ptr<ReaderInterface> reader);
  // An undecodable sample from the participant: counted, and on an ingest topic handed on.
  void OnUndecodable(const std::string& topic_name, const std::string& writer,
                     const std::string& what);
  // Takes `slot` (a topic's subscription or a service's server; kFailedPrecondition `refusal`
  // when taken already), runs `start` outside the lock, and frees the slot when that fails.
  Status StartOnce(bool& slot, const std::string& refusal, const std::function<Status()>& start);

  std::unique_ptr<ParticipantInterface> participant_;
  const TransportOptions options_;
  std::array<std::atomic<uint64_t>, kTopicCount> dropped_{};
  std::array<TopicWriter, kTopicCount> writers_;
  std::mutex readers_mutex_;  // guards subscribed_, served_ and readers_
  std::array<bool, kTopicCount> subscribed_{};
  std::array<bool, kServiceCount> served_{};
  std::function<void(core::UndecodableSample)> undecodable_handler_;  // guarded by readers_mutex_
  std::function<void(core::IdentityMismatch)> mismatch_handler_;      // guarded by readers_mutex_
  WriterDirectory writers_by_guid_;
  std::vector<std::unique_ptr<ReaderInterface>> readers_;
  std::mutex clients_mutex_;
  std::array<ClientEndpoints, kServiceCount> clients_;
};

// "map_query" from "placegraph/v2/map_query/request".
std::string ServiceShortName(Service service);

// CreateParticipant(vendor, options) in a DdsTransport; the same errors.
Result<std::unique_ptr<DdsTransport>> CreateDdsTransport(Vendor vendor,
                                                         const TransportOptions& options);

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_DDS_TRANSPORT_H_
