#include "service/transport/transport_interface.h"

#include <gtest/gtest.h>

namespace placegraph::transport {
namespace {

TEST(CreateTransport, FastDdsGivesAWorkingTransport) {
  TransportOptions options;
  options.domain_id = 124;
  options.require_loopback = true;
  auto transport = CreateTransport(Vendor::kFastDds, options);
  ASSERT_TRUE(transport.ok()) << transport.status().ToString();
  EXPECT_TRUE((*transport)->Advertise(Topic::kMapEvents).ok());
  EXPECT_EQ((*transport)->MatchedReaders(Topic::kMapEvents), 0);
}

TEST(CreateTransport, CycloneDdsIsNotBuiltYet) {
  auto transport = CreateTransport(Vendor::kCycloneDds, TransportOptions{});
  ASSERT_FALSE(transport.ok());
  EXPECT_EQ(transport.status().code(), ErrorCode::kUnavailable);
  EXPECT_EQ(transport.status().message(), "Cyclone DDS transport not built yet");
}

TEST(CreateTransport, InvalidOptionsAreRefusedNamingTheRule) {
  TransportOptions options;
  options.domain_id = 300;
  auto transport = CreateTransport(Vendor::kFastDds, options);
  ASSERT_FALSE(transport.ok());
  EXPECT_EQ(transport.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(transport.status().message(), "domain_id must be in [0, 232]");
}

}  // namespace
}  // namespace placegraph::transport
