// The client half of one request/reply service: sequence numbers, waiting for the reply that
// echoes them, re-sending while none came. DdsTransport::Call uses one per service; it knows
// nothing of DDS (sending and matching are passed in).
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_SERVICE_CLIENT_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_SERVICE_CLIENT_H_

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport {

class ServiceClient {
 public:
  // `matched()` is true once the request writer has matched a reader and the reply reader a
  // writer, i.e. a first request can no longer be lost to discovery still under way.
  ServiceClient(std::string service_name, std::function<bool()> matched);

  // A fresh sequence number for the next request. Thread-safe.
  uint64_t NextSequence() { return next_sequence_++; }

  // Waits until matched (up to `timeout`), calls `send()` to write the request carrying
  // `sequence`, and waits for OnReply(sequence, ...), calling `send()` again while none came:
  // after kFirstResend, then twice as long each time up to kResendPeriod. Thread-safe; several calls may wait at once. Errors: kTimeout "no placegraph
  // service answered <service> within N ms"; the first non-OK status `send()` returns.
  Result<Reply> Call(uint64_t sequence, const std::function<Status()>& send,
                     std::chrono::milliseconds timeout);

  // Delivers the reply to `sequence` (from the reply reader's thread). A reply nobody waits for
  // (a duplicate answer to a re-sent request, or one that came after its timeout) is dropped.
  void OnReply(uint64_t sequence, Result<Reply> reply);

  // A first request written the instant both ends matched can still be lost (the service's reader
  // may not have matched this writer yet: Cyclone, measured 100-200 ms lost per CLI call with a
  // fixed 200 ms); the service answers a re-sent request from its reply cache.
  static constexpr std::chrono::milliseconds kFirstResend{10};
  static constexpr std::chrono::milliseconds kResendPeriod{200};

 private:
  // Polls matched() until it holds or `deadline` passes.
  bool WaitForMatch(std::chrono::steady_clock::time_point deadline) const;

  const std::string service_name_;
  const std::function<bool()> matched_;
  std::atomic<uint64_t> next_sequence_{1};
  std::mutex mutex_;
  std::condition_variable replied_;
  std::map<uint64_t, std::optional<Result<Reply>>> pending_;  // by sequence number
};

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_SERVICE_CLIENT_H_
