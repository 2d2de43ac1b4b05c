#include "service/transport/fastdds/loopback_guard.h"

#include <string>

#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

namespace placegraph::transport::fastdds {
namespace {

constexpr const char* kLoopbackAddress = "127.0.0.1";

Status Refuse(const std::string& reason) {
  return FailedPrecondition(
      "loopback-only DDS required (PLACEGRAPH_LOOPBACK_ONLY=1 or require_loopback) but the Fast "
      "DDS "
      "participant profile " +
      reason +
      "; set FASTRTPS_DEFAULT_PROFILES_FILE to "
      "deploy/dds/fastdds_loopback.xml");
}

bool IsLoopbackUdpv4(const eprosima::fastrtps::rtps::Locator_t& locator) {
  // IPv4 addresses sit in the last four of the locator's sixteen address bytes; 127/8 is loopback.
  return locator.kind == LOCATOR_KIND_UDPv4 && locator.address[12] == 127;
}

}  // namespace

Status CheckLoopbackOnly(const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  const auto& transport = qos.transport();
  if (transport.use_builtin_transports) {
    return Refuse("still uses the builtin transports (UDPv4 on every interface, shared memory)");
  }
  if (transport.user_transports.empty()) return Refuse("has no user transport");
  for (size_t i = 0; i < transport.user_transports.size(); ++i) {
    const std::string which = "user transport " + std::to_string(i);
    const auto* udp = dynamic_cast<const eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(
        transport.user_transports[i].get());
    if (udp == nullptr) return Refuse("has " + which + " that is not UDPv4");
    if (udp->interfaceWhiteList.empty()) {
      return Refuse("has " + which +
                    " without an interface whitelist (it would use every interface)");
    }
    for (const std::string& address : udp->interfaceWhiteList) {
      if (address != kLoopbackAddress) {
        return Refuse("whitelists " + address + " in " + which + " (only 127.0.0.1 is allowed)");
      }
    }
  }
  for (const auto& peer : qos.wire_protocol().builtin.initialPeersList) {
    if (!IsLoopbackUdpv4(peer)) {
      return Refuse("lists an initial peer that is not a UDPv4 loopback address");
    }
  }
  return Status::Ok();
}

}  // namespace placegraph::transport::fastdds
