// TransportInterface over Fast DDS 2.9: one DomainParticipant, topics and endpoints made on first
// use with placegraph's QoS. CreateTransport(Vendor::kFastDds, ...) returns one; nothing else
// names this class, and no Fast DDS or generated header is reachable through this one.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_FASTDDS_TRANSPORT_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_FASTDDS_TRANSPORT_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::fastdds {

class FastDdsTransport final : public TransportInterface {
 public:
  // Loads the Fast DDS XML profiles, checks them against the loopback guard when loopback is
  // required (options or PLACEGRAPH_LOOPBACK_ONLY=1) and creates the participant. Errors:
  // kInvalidArgument from options.Validate(), kFailedPrecondition from the guard, kUnavailable
  // when Fast DDS refuses the participant.
  static Result<std::unique_ptr<FastDdsTransport>> Create(const TransportOptions& options);

  // Stops every handler (waiting for one in progress), then deletes all DDS entities. No other
  // method may run concurrently, nor may a handler destroy its own transport.
  ~FastDdsTransport() override;

  FastDdsTransport(const FastDdsTransport&) = delete;
  FastDdsTransport& operator=(const FastDdsTransport&) = delete;

  Status Publish(const TopicMessage& message) override;
  Status Advertise(Topic topic) override;
  // Handlers run on Fast DDS receive threads and must not block for long: a handler holds up
  // every later sample of its topic. A handler may Publish on topics this transport already
  // writes (Advertise them beforehand); creating a writer or reader, or a Call, from a handler of
  // the same transport returns kFailedPrecondition, because Fast DDS 2.9 would deadlock.
  Status Subscribe(Topic topic, std::function<void(TopicMessage)> handler) override;
  Status ReleaseHistory(Topic topic) override;
  Result<bool> ReleaseDeliveredHistory(Topic topic, std::chrono::milliseconds max_wait) override;
  // A request the adapter cannot read is answered with kInvalidArgument; a reply that does not
  // fit the IDL is replaced by a kInternal reply naming the broken bound.
  Status Serve(Service service, std::function<Reply(const Request&)> handler) override;
  Result<Reply> Call(const Request& request, std::chrono::milliseconds timeout) override;
  int MatchedReaders(Topic topic) override;

  // Samples received on `topic` and dropped because they could not be converted (an enum value
  // outside the IDL's list). Thread-safe.
  uint64_t DroppedSamples(Topic topic) const;

  // This transport's id in RequestHeader.client_id: "fastdds-" and the participant's GUID prefix.
  const std::string& client_id() const;

 private:
  struct Impl;
  explicit FastDdsTransport(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_FASTDDS_TRANSPORT_H_
