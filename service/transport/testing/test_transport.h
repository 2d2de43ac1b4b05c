// Loopback transports of either vendor for the conformance suite, the vendor parameters its cases
// run over, and an inbox that collects what a subscription handler receives so a case can wait
// for it. Test code only.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_TESTING_TEST_TRANSPORT_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_TESTING_TEST_TRANSPORT_H_

#include <chrono>
#include <cstdlib>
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

#include "service/transport/dds_transport.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::testing {

inline const char* VendorName(Vendor vendor) {
  return vendor == Vendor::kFastDds ? "FastDds" : "CycloneDds";
}

// Which vendor each side of a case runs.
struct VendorPair {
  Vendor sender;    // publisher, or the calling client
  Vendor receiver;  // subscriber, or the serving side
};

// "CycloneDdsToFastDds", for test names.
inline std::string PairName(const ::testing::TestParamInfo<VendorPair>& info) {
  return std::string(VendorName(info.param.sender)) + "To" + VendorName(info.param.receiver);
}
inline std::string SingleName(const ::testing::TestParamInfo<Vendor>& info) {
  return VendorName(info.param);
}

// Each vendor with itself, and across vendors both ways.
inline auto EveryPair() {
  return ::testing::Values(VendorPair{Vendor::kFastDds, Vendor::kFastDds},
                           VendorPair{Vendor::kCycloneDds, Vendor::kCycloneDds},
                           VendorPair{Vendor::kFastDds, Vendor::kCycloneDds},
                           VendorPair{Vendor::kCycloneDds, Vendor::kFastDds});
}
inline auto EveryVendor() { return ::testing::Values(Vendor::kFastDds, Vendor::kCycloneDds); }

// The test's DDS domain (PLACEGRAPH_TEST_DOMAIN, see placegraph_add_test) plus `offset`.
inline int Domain(int offset) {
  const char* base = std::getenv("PLACEGRAPH_TEST_DOMAIN");
  return (base != nullptr ? std::atoi(base) : 50) + offset;
}

// A transport that must stay on loopback; nullptr (and a test failure) when creation fails.
inline std::unique_ptr<DdsTransport> MakeTransport(Vendor vendor, int domain_id,
                                                   const std::string& name) {
  TransportOptions options;
  options.domain_id = domain_id;
  options.participant_name = name;
  options.require_loopback = true;
  auto transport = CreateDdsTransport(vendor, options);
  EXPECT_TRUE(transport.ok()) << transport.status().ToString();
  return transport.ok() ? std::move(*transport) : nullptr;
}

// Matching is asynchronous; VOLATILE topics only deliver to readers matched at write time.
inline bool WaitForReaders(TransportInterface& transport, Topic topic, int count) {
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

}  // namespace placegraph::transport::testing

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_TESTING_TEST_TRANSPORT_H_
