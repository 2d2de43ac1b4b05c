#include "service/transport/robot_identity.h"

#include <gtest/gtest.h>

namespace placegraph::transport {
namespace {

using Partitions = std::optional<std::vector<std::string>>;

TEST(IngestPartition, DefaultPartitionWithoutSecurity) {
  EXPECT_EQ(IngestPartition(SecurityOptions{}, true), "");
  EXPECT_EQ(IngestPartition(SecurityOptions{}, false), "");
}

TEST(IngestPartition, RobotWritesInItsNameDaemonReadsEvery) {
  SecurityOptions security;
  security.identity_certificate = "/pki/robots/robot-1/identity.pem";
  security.identity_name = "robot-1";
  EXPECT_EQ(IngestPartition(security, true), "robot-1");
  EXPECT_EQ(IngestPartition(security, false), "*");
}

TEST(WrongIdentity, OwnPartitionMatches) {
  EXPECT_FALSE(WrongIdentity(Partitions({"robot-1"}), "robot-1").has_value());
}

TEST(WrongIdentity, AnotherRobotsPartitionIsNamed) {
  EXPECT_EQ(WrongIdentity(Partitions({"robot-1"}), "robot-2"), "robot-1");
}

TEST(WrongIdentity, NoPartitionSeveralOrUnknownNeverMatch) {
  EXPECT_EQ(WrongIdentity(Partitions(std::vector<std::string>{}), "robot-1"), "");
  EXPECT_EQ(WrongIdentity(Partitions({"robot-1", "robot-2"}), "robot-1"), "robot-1,robot-2");
  EXPECT_EQ(WrongIdentity(std::nullopt, "robot-1"), "");
}

}  // namespace
}  // namespace placegraph::transport
