// Loopback Fast DDS transports for tests, and an inbox that collects what a subscription handler
// receives so a test can wait for it. Used by the adapter's DDS tests; test code only.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_TEST_TRANSPORT_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_TEST_TRANSPORT_H_

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "service/transport/fastdds/fastdds_transport.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::fastdds::testing {

// A transport that must stay on loopback; nullptr (and a test failure) when creation fails.
inline std::unique_ptr<FastDdsTransport> MakeTransport(int domain_id, const std::string& name) {
  TransportOptions options;
  options.domain_id = domain_id;
  options.participant_name = name;
  options.require_loopback = true;
  auto transport = FastDdsTransport::Create(options);
  EXPECT_TRUE(transport.ok()) << transport.status().ToString();
  return transport.ok() ? std::move(*transport) : nullptr;
}

// Matching is asynchronous; VOLATILE topics only deliver to readers matched at write time.
inline bool WaitForReaders(FastDdsTransport& transport, Topic topic, int count) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (transport.MatchedReaders(topic) < count) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

template <typename Core>
class Inbox {
 public:
  // The handler to pass to Subscribe; the inbox must outlive the subscription's transport.
  std::function<void(TopicMessage)> Handler() {
    return [this](TopicMessage message) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        messages_.push_back(std::get<Core>(std::move(message)));
      }
      arrived_.notify_all();
    };
  }

  // True once at least `count` messages arrived, false when `timeout` passed first.
  bool WaitFor(size_t count, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    std::unique_lock<std::mutex> lock(mutex_);
    return arrived_.wait_for(lock, timeout, [&] { return messages_.size() >= count; });
  }

  std::vector<Core> messages() {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_;
  }

  size_t size() {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_.size();
  }

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<Core> messages_;
};

}  // namespace placegraph::transport::fastdds::testing

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_TEST_TRANSPORT_H_
