// The small per-vendor seam DdsTransport runs over: one DDS participant that creates typed
// writers and readers of the placegraph wire types. Each vendor adapter (fastdds/, cyclonedds/)
// implements it with field copies and its own entities; DdsTransport and the raw test peers in
// testing/ are its only callers. Bounds, QoS policy and request/reply serving are not in here.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_PARTICIPANT_INTERFACE_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_PARTICIPANT_INTERFACE_H_

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "service/core/status.h"
#include "service/transport/endpoint_qos.h"
#include "service/transport/message_dispatch.h"
#include "service/transport/reply_cache.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport {

namespace internal {
template <typename Variant>
struct ConstPointers;
template <typename... Ts>
struct ConstPointers<std::variant<Ts...>> {
  using type = std::variant<const Ts*...>;
};
}  // namespace internal

// One core value of a wire type, not owned: what a writer sends.
using WireMessageRef = internal::ConstPointers<WireMessage>::type;

// The WireMessageRef of the value `message` (a TopicMessage, Request or Reply) holds.
template <typename Variant>
WireMessageRef RefOf(const Variant& message) {
  return std::visit([](const auto& value) -> WireMessageRef { return &value; }, message);
}

// What an endpoint is: its topic, its type (a WireMessage index) and its QoS.
struct EndpointSpec {
  std::string topic_name;
  size_t wire_type = 0;
  EndpointQos qos;
};

class WriterInterface {
 public:
  // Does not delete the vendor's writer: the participant deletes every entity it made.
  virtual ~WriterInterface() = default;

  // Copies `message` (of the writer's type) into the vendor's type, the header of a request or
  // reply from `correlation` (and a reply's status), and writes it. Checks no bound: the caller
  // did (CheckWireBounds). Thread-safe, but not concurrently with ClearHistory. Errors:
  // kUnavailable when the vendor refuses the write (e.g. a history full of unacknowledged samples).
  virtual Status Write(WireMessageRef message, const Correlation& correlation) = 0;

  // Drops every sample written so far from the writer's history (a late joiner gets none of them).
  // The caller keeps Write from running meanwhile. kUnavailable when the vendor fails.
  virtual Status ClearHistory() = 0;

  // Waits at most `max_wait` for every matched reader to acknowledge every sample written: true
  // when they did, false when the wait ran out, an error (kUnavailable) when the vendor failed.
  virtual Result<bool> WaitForAcknowledgments(std::chrono::milliseconds max_wait) = 0;

  // Remote readers matched now (0 when the vendor cannot tell). Thread-safe.
  virtual int MatchedReaders() = 0;
};

class ReaderInterface {
 public:
  // Does not delete the vendor's reader: the participant deletes every entity it made.
  virtual ~ReaderInterface() = default;

  // Remote writers matched now (0 when the vendor cannot tell). Thread-safe.
  virtual int MatchedWriters() = 0;
};

// Receives each valid sample a reader takes, copied into its core type (no check done: the caller
// checks the enums; ids as sent, never cut), for a request or reply its header's client id and
// sequence number (empty for topic messages), and the GUID of the DDS writer that sent it (32 hex
// digits; empty when the vendor cannot tell). Runs on a thread of the participant, one sample at
// a time per reader.
using SampleCallback =
    std::function<void(WireMessage message, Correlation correlation, const std::string& writer)>;

// Receives each sample a reader of the participant got and could not decode (malformed CDR, a
// string over its bound or without its closing NUL, an enum the vendor refuses): its topic name,
// its writer's GUID (as in SampleCallback) and why, as far as the vendor tells. Runs on a
// participant or vendor thread.
using UndecodableCallback = std::function<void(
    const std::string& topic_name, const std::string& writer, const std::string& what)>;

class ParticipantInterface {
 public:
  // Stops every reader callback (waiting for one in progress; none runs afterwards), then deletes
  // every entity. Must not be called from a callback.
  virtual ~ParticipantInterface() = default;

  // Creates a writer (reader) of `spec`, creating its topic on first use. Thread-safe; see
  // CallbackRestriction() for calls from a callback. kUnavailable when the vendor refuses.
  virtual Result<std::unique_ptr<WriterInterface>> CreateWriter(const EndpointSpec& spec) = 0;
  virtual Result<std::unique_ptr<ReaderInterface>> CreateReader(const EndpointSpec& spec,
                                                                SampleCallback callback) = 0;

  // Where undecodable samples go from now on. Call once, before the first CreateReader; the
  // callback must outlive the participant's readers.
  virtual void SetUndecodableCallback(UndecodableCallback callback) = 0;

  // "<vendor>-<participant GUID in hex>": unique per participant, at most 64 characters.
  virtual const std::string& client_id() const = 0;

  // The DDS partitions the remote writer `writer` (a GUID as in SampleCallback) announced in
  // discovery, waiting at most `max_wait` for discovery to tell; nullopt when unknown.
  // Thread-safe.
  virtual std::optional<std::vector<std::string>> PartitionsOf(
      const std::string& writer, std::chrono::milliseconds max_wait) const = 0;

  // True when the calling thread runs one of this participant's reader callbacks.
  virtual bool InCallback() const = 0;

  // Empty when a callback may create endpoints and wait for replies; otherwise why it must not
  // (DdsTransport refuses those from a callback with kFailedPrecondition naming this reason).
  virtual std::string_view CallbackRestriction() const = 0;
};

// The participant of `vendor` on options.domain_id, after options.Validate() and, when loopback
// is required, CheckLoopbackConfinement. Errors: kInvalidArgument, kFailedPrecondition (the
// loopback guard), kUnavailable (the vendor refused the participant).
Result<std::unique_ptr<ParticipantInterface>> CreateParticipant(Vendor vendor,
                                                                const TransportOptions& options);

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_PARTICIPANT_INTERFACE_H_
