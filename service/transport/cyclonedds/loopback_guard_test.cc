#include "service/transport/cyclonedds/loopback_guard.h"

#include <cstdlib>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/transport/transport_interface.h"

namespace placegraph::transport::cyclonedds {
namespace {

using ::testing::HasSubstr;

// A configuration with `general` inside <General> and `discovery` inside <Discovery>.
std::string Config(const std::string& general, const std::string& discovery = "") {
  return "<CycloneDDS><Domain id=\"any\"><General>" + general + "</General><Discovery>" +
         discovery + "</Discovery></Domain></CycloneDDS>";
}

const std::string kLo = "<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>";
const std::string kNoMulticast = "<AllowMulticast>false</AllowMulticast>";

TEST(CycloneLoopbackGuard, TheRepositoryProfileIsAccepted) {
  // placegraph_add_test points CYCLONEDDS_URI at deploy/dds/cyclonedds_loopback.xml.
  const char* uri = std::getenv("CYCLONEDDS_URI");
  ASSERT_NE(uri, nullptr);
  EXPECT_THAT(uri, HasSubstr("deploy/dds/cyclonedds_loopback.xml"));
  const Status status = CheckLoopbackOnly(uri, 0);
  EXPECT_TRUE(status.ok()) << status.ToString();
}

TEST(CycloneLoopbackGuard, InlineLoopbackConfigurationIsAccepted) {
  const std::string inline_xml =
      Config(kLo + kNoMulticast, "<Peers><Peer address=\"127.0.0.1\"/></Peers>");
  EXPECT_TRUE(CheckLoopbackOnly(inline_xml.c_str(), 3).ok());
  EXPECT_TRUE(CheckLoopbackOnly(
                  Config("<Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>" +
                         kNoMulticast)
                      .c_str(),
                  3)
                  .ok());
}

TEST(CycloneLoopbackGuard, UnsetUriIsRefusedNamingTheProfile) {
  const Status status = CheckLoopbackOnly(nullptr, 0);
  EXPECT_EQ(status.code(), ErrorCode::kFailedPrecondition);
  EXPECT_THAT(status.message(), HasSubstr("CYCLONEDDS_URI is unset"));
  EXPECT_THAT(status.message(), HasSubstr("deploy/dds/cyclonedds_loopback.xml"));
}

TEST(CycloneLoopbackGuard, AnInterfaceOtherThanLoIsRefused) {
  const Status status = CheckLoopbackOnly(
      Config("<Interfaces><NetworkInterface name=\"lo\"/><NetworkInterface name=\"eth0\"/>"
             "</Interfaces>" +
             kNoMulticast)
          .c_str(),
      0);
  EXPECT_EQ(status.code(), ErrorCode::kFailedPrecondition);
  EXPECT_THAT(status.message(), HasSubstr("'eth0'"));
}

TEST(CycloneLoopbackGuard, AnAutodeterminedOrMissingInterfaceIsRefused) {
  EXPECT_THAT(
      CheckLoopbackOnly(
          Config("<Interfaces><NetworkInterface autodetermine=\"true\"/></Interfaces>" + kNoMulticast)
              .c_str(),
          0)
          .message(),
      HasSubstr("autodetermine"));
  EXPECT_THAT(CheckLoopbackOnly(Config(kNoMulticast).c_str(), 0).message(),
              HasSubstr("selects no network interface"));
}

TEST(CycloneLoopbackGuard, MulticastMustBeSwitchedOff) {
  EXPECT_THAT(CheckLoopbackOnly(Config(kLo).c_str(), 0).message(), HasSubstr("AllowMulticast"));
  EXPECT_THAT(
      CheckLoopbackOnly(Config(kLo + "<AllowMulticast>spdp</AllowMulticast>").c_str(), 0).message(),
      HasSubstr("AllowMulticast"));
}

TEST(CycloneLoopbackGuard, APeerBeyondLoopbackIsRefused) {
  const Status status = CheckLoopbackOnly(
      Config(kLo + kNoMulticast,
             "<Peers><Peer address=\"127.0.0.1\"/><Peer address=\"10.1.2.3\"/></Peers>")
          .c_str(),
      0);
  EXPECT_EQ(status.code(), ErrorCode::kFailedPrecondition);
  EXPECT_THAT(status.message(), HasSubstr("'10.1.2.3'"));
}

TEST(CycloneLoopbackGuard, OnlyTheDomainSectionsThatApplyCount) {
  const std::string other_domain =
      "<CycloneDDS><Domain id=\"7\"><General>" + kLo + kNoMulticast +
      "</General></Domain></CycloneDDS>";
  EXPECT_TRUE(CheckLoopbackOnly(other_domain.c_str(), 7).ok());
  EXPECT_THAT(CheckLoopbackOnly(other_domain.c_str(), 8).message(),
              HasSubstr("selects no network interface"));
}

TEST(CycloneLoopbackGuard, FilesAreReadInOrderAndTheLastMulticastSettingWins) {
  const std::string dir = ::testing::TempDir();
  const std::string first = dir + "/cyclone-first.xml", second = dir + "/cyclone-second.xml";
  std::ofstream(first) << Config(kLo + kNoMulticast);
  std::ofstream(second) << Config("<AllowMulticast>true</AllowMulticast>");
  EXPECT_TRUE(CheckLoopbackOnly(("file://" + first).c_str(), 0).ok());
  EXPECT_THAT(CheckLoopbackOnly(("file://" + first + ",file://" + second).c_str(), 0).message(),
              HasSubstr("AllowMulticast"));
  std::remove(first.c_str());
  std::remove(second.c_str());
}

TEST(CycloneLoopbackGuard, UnreadableOrMalformedConfigurationIsRefused) {
  EXPECT_THAT(CheckLoopbackOnly("file:///no/such/cyclone.xml", 0).message(),
              HasSubstr("cannot read the Cyclone DDS configuration file /no/such/cyclone.xml"));
  EXPECT_THAT(CheckLoopbackOnly("<CycloneDDS><Domain>", 0).message(),
              HasSubstr("is not well-formed XML"));
}

TEST(CycloneLoopbackGuard, TransportRefusesToStartWithoutCreatingAParticipant) {
  const std::string saved = std::getenv("CYCLONEDDS_URI");
  setenv("CYCLONEDDS_URI", Config(kLo).c_str(), 1);
  TransportOptions options;
  options.domain_id = 152;
  options.require_loopback = true;
  auto transport = CreateTransport(Vendor::kCycloneDds, options);
  setenv("CYCLONEDDS_URI", saved.c_str(), 1);
  ASSERT_FALSE(transport.ok());
  EXPECT_EQ(transport.status().code(), ErrorCode::kFailedPrecondition);
  EXPECT_THAT(transport.status().message(), HasSubstr("loopback-only DDS required"));
}

}  // namespace
}  // namespace placegraph::transport::cyclonedds
