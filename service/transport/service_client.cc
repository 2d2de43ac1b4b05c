#include "service/transport/service_client.h"

#include <algorithm>
#include <thread>
#include <utility>

namespace placegraph::transport {
namespace {

using Clock = std::chrono::steady_clock;

// Matching happens once per client and takes a few milliseconds on loopback.
constexpr std::chrono::milliseconds kMatchPollPeriod{2};

}  // namespace

ServiceClient::ServiceClient(std::string service_name, std::function<bool()> matched)
    : service_name_(std::move(service_name)), matched_(std::move(matched)) {}

bool ServiceClient::WaitForMatch(Clock::time_point deadline) const {
  while (!matched_()) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(kMatchPollPeriod);
  }
  return true;
}

Result<Reply> ServiceClient::Call(uint64_t sequence, const std::function<Status()>& send,
                                  std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  const Status timed_out = Timeout("no placegraph service answered " + service_name_ + " within " +
                                   std::to_string(timeout.count()) + " ms");
  if (!WaitForMatch(deadline)) return timed_out;

  std::unique_lock<std::mutex> lock(mutex_);
  pending_.emplace(sequence, std::nullopt);
  std::chrono::milliseconds resend_after = kFirstResend;
  while (true) {
    // Written without the lock: on some paths the reply arrives on this very thread.
    lock.unlock();
    Status sent = send();
    lock.lock();
    if (!sent.ok()) {
      pending_.erase(sequence);
      return sent;
    }
    const Clock::time_point resend_at = std::min(Clock::now() + resend_after, deadline);
    resend_after = std::min(2 * resend_after, kResendPeriod);
    replied_.wait_until(lock, resend_at, [&] { return pending_.at(sequence).has_value(); });
    auto it = pending_.find(sequence);
    if (it->second.has_value()) {
      Result<Reply> reply = std::move(*it->second);
      pending_.erase(it);
      return reply;
    }
    if (Clock::now() >= deadline) {
      pending_.erase(it);
      return timed_out;
    }
  }
}

void ServiceClient::OnReply(uint64_t sequence, Result<Reply> reply) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = pending_.find(sequence);
    if (it == pending_.end() || it->second.has_value()) return;
    it->second = std::move(reply);
  }
  replied_.notify_all();
}

}  // namespace placegraph::transport
