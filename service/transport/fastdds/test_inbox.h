// Collects what a subscription handler receives so a test can wait for it. Used by the Fast DDS
// adapter's tests; test code only.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_TEST_INBOX_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_TEST_INBOX_H_

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <utility>
#include <variant>
#include <vector>

#include "service/transport/transport_interface.h"

namespace placegraph::transport::fastdds::testing {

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

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_TEST_INBOX_H_
