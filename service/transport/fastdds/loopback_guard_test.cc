#include "service/transport/fastdds/loopback_guard.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/transport/transport_interface.h"

extern char** environ;

namespace placegraph::transport::fastdds {
namespace {

namespace dds = eprosima::fastdds::dds;
using ::testing::HasSubstr;

dds::DomainParticipantQos LoopbackQos() {
  dds::DomainParticipantQos qos;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  qos.transport().user_transports.push_back(udp);
  qos.transport().use_builtin_transports = false;
  return qos;
}

// A profile file in a fresh temporary directory, removed with the object.
class TempProfile {
 public:
  explicit TempProfile(const std::string& xml) {
    dir_ = std::filesystem::temp_directory_path() /
           ("placegraph_guard_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    std::filesystem::create_directories(dir_);
    std::ofstream(path()) << xml;
  }
  ~TempProfile() { std::filesystem::remove_all(dir_); }
  std::string path() const { return (dir_ / "profile.xml").string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path dir_;
};

std::string ParticipantProfile(const std::string& name, bool builtin_transports,
                               const std::string& whitelisted, bool is_default) {
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <transport_descriptors><transport_descriptor>
    <transport_id>)" +
         name + R"(_udp</transport_id><type>UDPv4</type>
    <interfaceWhiteList><address>)" +
         whitelisted + R"(</address></interfaceWhiteList>
  </transport_descriptor></transport_descriptors>
  <participant profile_name=")" +
         name + R"(" is_default_profile=")" + (is_default ? "true" : "false") + R"("><rtps>
    <useBuiltinTransports>)" +
         (builtin_transports ? "true" : "false") + R"(</useBuiltinTransports>
    <userTransports><transport_id>)" +
         name + R"(_udp</transport_id></userTransports>
  </rtps></participant>
</profiles></dds>)";
}

TEST(CheckLoopbackOnly, CompiledInDefaultWithBuiltinTransportsIsRefused) {
  const Status status = CheckLoopbackOnly(dds::DomainParticipantQos());
  EXPECT_EQ(status.code(), ErrorCode::kFailedPrecondition);
  EXPECT_THAT(status.message(), HasSubstr("builtin transports"));
  EXPECT_THAT(status.message(), HasSubstr("FASTRTPS_DEFAULT_PROFILES_FILE"));
  EXPECT_THAT(status.message(), HasSubstr("deploy/dds/fastdds_loopback.xml"));
}

TEST(CheckLoopbackOnly, UdpWhitelistedToLoopbackIsAccepted) {
  EXPECT_TRUE(CheckLoopbackOnly(LoopbackQos()).ok());
}

TEST(CheckLoopbackOnly, UdpWithoutWhitelistIsRefused) {
  dds::DomainParticipantQos qos = LoopbackQos();
  qos.transport().user_transports.push_back(
      std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  EXPECT_THAT(CheckLoopbackOnly(qos).message(), HasSubstr("without an interface whitelist"));
}

TEST(CheckLoopbackOnly, WhitelistOfAnotherAddressIsRefused) {
  dds::DomainParticipantQos qos = LoopbackQos();
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = {"127.0.0.1", "10.1.2.3"};
  qos.transport().user_transports = {udp};
  EXPECT_THAT(CheckLoopbackOnly(qos).message(), HasSubstr("whitelists 10.1.2.3"));
}

TEST(CheckLoopbackOnly, SharedMemoryTransportIsRefused) {
  dds::DomainParticipantQos qos = LoopbackQos();
  qos.transport().user_transports.push_back(
      std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  EXPECT_THAT(CheckLoopbackOnly(qos).message(), HasSubstr("not UDPv4"));
}

TEST(CheckLoopbackOnly, InitialPeerOffLoopbackIsRefused) {
  dds::DomainParticipantQos qos = LoopbackQos();
  eprosima::fastrtps::rtps::Locator_t peer;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 192, 168, 7, 9);
  qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  EXPECT_THAT(CheckLoopbackOnly(qos).message(), HasSubstr("initial peer"));
}

TEST(CheckLoopbackOnly, ShippedLoopbackProfilePasses) {
  const char* source_dir = std::getenv("PLACEGRAPH_SOURCE_DIR");
  ASSERT_NE(source_dir, nullptr) << "run through ctest, which sets PLACEGRAPH_SOURCE_DIR";
  auto* factory = dds::DomainParticipantFactory::get_instance();
  ASSERT_EQ(
      factory->load_XML_profiles_file(std::string(source_dir) + "/deploy/dds/fastdds_loopback.xml"),
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  dds::DomainParticipantQos qos;
  ASSERT_EQ(factory->get_participant_qos_from_profile("placegraph_loopback", qos),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_TRUE(CheckLoopbackOnly(qos).ok()) << CheckLoopbackOnly(qos).message();
}

TEST(CheckLoopbackOnly, ProfileFileWithBuiltinTransportsIsRefused) {
  TempProfile profile(ParticipantProfile("guard_builtin", true, "127.0.0.1", false));
  auto* factory = dds::DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->load_XML_profiles_file(profile.path()),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  dds::DomainParticipantQos qos;
  ASSERT_EQ(factory->get_participant_qos_from_profile("guard_builtin", qos),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_THAT(CheckLoopbackOnly(qos).message(), HasSubstr("builtin transports"));
}

// Run only as the child of the test below, with its profile as the process's default one.
TEST(TransportCreationChild, IsRefusedByTheGuard) {
  if (std::getenv("PLACEGRAPH_GUARD_CHILD") == nullptr) GTEST_SKIP() << "child process only";
  TransportOptions options;
  options.domain_id = 101;
  options.require_loopback = true;
  auto transport = CreateTransport(Vendor::kFastDds, options);
  ASSERT_FALSE(transport.ok());
  EXPECT_EQ(transport.status().code(), ErrorCode::kFailedPrecondition);
  EXPECT_THAT(transport.status().message(), HasSubstr("whitelists 127.0.0.2"));
}

TEST(TransportCreation, DefaultProfileOffTheLoopbackAddressIsRefusedBeforeAnyTraffic) {
  // 127.0.0.2 is still loopback, so even a broken guard sends nothing off this machine; the
  // guard must refuse it all the same because it is not 127.0.0.1.
  TempProfile profile(ParticipantProfile("guard_child", false, "127.0.0.2", true));
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::string(*e).rfind("FASTRTPS_DEFAULT_PROFILES_FILE=", 0) != 0) env_strings.push_back(*e);
  }
  env_strings.push_back("FASTRTPS_DEFAULT_PROFILES_FILE=" + profile.path());
  env_strings.push_back("PLACEGRAPH_GUARD_CHILD=1");
  std::vector<char*> env;
  for (std::string& s : env_strings) env.push_back(s.data());
  env.push_back(nullptr);
  std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::string filter = "--gtest_filter=TransportCreationChild.*";
  std::vector<char*> argv = {self.data(), filter.data(), nullptr};
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, self.c_str(), nullptr, nullptr, argv.data(), env.data()), 0);
  int wait_status = 0;
  ASSERT_EQ(waitpid(child, &wait_status, 0), child);
  ASSERT_TRUE(WIFEXITED(wait_status));
  EXPECT_EQ(WEXITSTATUS(wait_status), 0) << "the child's transport was not refused";
}

}  // namespace
}  // namespace placegraph::transport::fastdds
