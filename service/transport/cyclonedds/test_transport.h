// Loopback transports of either vendor for the Cyclone DDS adapter's tests, which run each case
// Cyclone to Cyclone and across vendors (Fast DDS <-> Cyclone over loopback UDP). Test code only.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_TEST_TRANSPORT_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_TEST_TRANSPORT_H_

#include <chrono>
#include <memory>
#include <ostream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "service/transport/fastdds/test_transport.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::cyclonedds::testing {

using fastdds::testing::Inbox;

// Which vendor each side of a test case runs.
struct VendorPair {
  Vendor sender;    // publisher, or the calling client
  Vendor receiver;  // subscriber, or the serving side
};

inline const char* VendorName(Vendor vendor) {
  return vendor == Vendor::kFastDds ? "FastDds" : "CycloneDds";
}

// "CycloneDdsToFastDds", for test names.
inline std::string PairName(const ::testing::TestParamInfo<VendorPair>& info) {
  return std::string(VendorName(info.param.sender)) + "To" + VendorName(info.param.receiver);
}

// Every pair with a Cyclone side: the Fast DDS adapter's own tests cover Fast DDS to Fast DDS.
inline auto PairsWithCyclone() {
  return ::testing::Values(VendorPair{Vendor::kCycloneDds, Vendor::kCycloneDds},
                           VendorPair{Vendor::kFastDds, Vendor::kCycloneDds},
                           VendorPair{Vendor::kCycloneDds, Vendor::kFastDds});
}

// A transport that must stay on loopback; nullptr (and a test failure) when creation fails.
inline std::unique_ptr<TransportInterface> MakeTransport(Vendor vendor, int domain_id,
                                                         const std::string& name) {
  TransportOptions options;
  options.domain_id = domain_id;
  options.participant_name = name;
  options.require_loopback = true;
  auto transport = CreateTransport(vendor, options);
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

}  // namespace placegraph::transport::cyclonedds::testing

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_TEST_TRANSPORT_H_
