// TransportInterface over Cyclone DDS 0.10 (C API): one participant, topics and endpoints made on
// first use with placegraph's QoS, on the wire the same as the Fast DDS adapter so the two
// interoperate. CreateTransport(Vendor::kCycloneDds, ...) returns one; no Cyclone or generated
// header is reachable through this one.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CYCLONEDDS_TRANSPORT_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CYCLONEDDS_TRANSPORT_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::cyclonedds {

class CycloneDdsTransport final : public TransportInterface {
 public:
  // Checks CYCLONEDDS_URI against the loopback guard when loopback is required (options or
  // PLACEGRAPH_LOOPBACK_ONLY=1) and creates the participant. Errors: kInvalidArgument from
  // options.Validate(), kFailedPrecondition from the guard, kUnavailable when Cyclone refuses the
  // participant.
  static Result<std::unique_ptr<CycloneDdsTransport>> Create(const TransportOptions& options);

  // Stops every handler (waiting for one in progress), then deletes all DDS entities. No other
  // method may run concurrently, nor may a handler destroy its own transport.
  ~CycloneDdsTransport() override;

  CycloneDdsTransport(const CycloneDdsTransport&) = delete;
  CycloneDdsTransport& operator=(const CycloneDdsTransport&) = delete;

  // A write of an ingest topic waits up to 30 s while Cyclone throttles on unacknowledged data,
  // then is refused with kUnavailable.
  Status Publish(const TopicMessage& message) override;
  Status Advertise(Topic topic) override;
  // Each subscription has its own thread (not one of Cyclone's): a handler may publish, subscribe
  // or Call on this transport; it holds up only later samples of its own topic.
  Status Subscribe(Topic topic, std::function<void(TopicMessage)> handler) override;
  // Replaces the topic's writer by a fresh one (Cyclone has no clear_history); the old writer
  // lingers until its samples are acknowledged (at most 1 s, Cyclone's WriterLingerDuration).
  Status ReleaseHistory(Topic topic) override;
  Result<bool> ReleaseDeliveredHistory(Topic topic, std::chrono::milliseconds max_wait) override;
  // A request the adapter cannot read is answered with kInvalidArgument; a reply that does not
  // fit the IDL is replaced by a kInternal reply naming the broken bound.
  Status Serve(Service service, std::function<Reply(const Request&)> handler) override;
  Result<Reply> Call(const Request& request, std::chrono::milliseconds timeout) override;
  int MatchedReaders(Topic topic) override;

  // Samples received on `topic` and dropped because they could not be converted (an enum value
  // outside the IDL's list). Samples over the IDL's bounds never get this far: Cyclone drops
  // them itself. Thread-safe.
  uint64_t DroppedSamples(Topic topic) const;

  // This transport's id in RequestHeader.client_id: "cyclonedds-" and the participant's GUID.
  const std::string& client_id() const;

 private:
  struct Impl;
  explicit CycloneDdsTransport(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CYCLONEDDS_TRANSPORT_H_
