#include "service/transport/transport_interface.h"

#include <gtest/gtest.h>

namespace placegraph::transport {
namespace {

TEST(CreateTransport, EveryVendorGivesAWorkingTransport) {
  TransportOptions options;
  options.domain_id = 124;
  options.require_loopback = true;
  for (Vendor vendor : {Vendor::kFastDds, Vendor::kCycloneDds}) {
    auto transport = CreateTransport(vendor, options);
    ASSERT_TRUE(transport.ok()) << transport.status().ToString();
    EXPECT_TRUE((*transport)->Advertise(Topic::kMapEvents).ok());
    EXPECT_EQ((*transport)->MatchedReaders(Topic::kMapEvents), 0);
  }
}

TEST(CreateTransport, InvalidOptionsAreRefusedNamingTheRule) {
  TransportOptions options;
  options.domain_id = 300;
  for (Vendor vendor : {Vendor::kFastDds, Vendor::kCycloneDds}) {
    auto transport = CreateTransport(vendor, options);
    ASSERT_FALSE(transport.ok());
    EXPECT_EQ(transport.status().code(), ErrorCode::kInvalidArgument);
    EXPECT_EQ(transport.status().message(), "domain_id must be in [0, 232]");
  }
}

}  // namespace
}  // namespace placegraph::transport
