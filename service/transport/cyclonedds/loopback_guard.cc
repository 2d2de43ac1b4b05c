#include "service/transport/cyclonedds/loopback_guard.h"

#include <string>

#include "service/transport/cyclonedds/network_settings.h"

namespace placegraph::transport::cyclonedds {
namespace {

Status Refuse(const std::string& reason) {
  return FailedPrecondition(
      "loopback-only DDS required (PLACEGRAPH_LOOPBACK_ONLY=1 or require_loopback) but the "
      "Cyclone DDS configuration " +
      reason + "; set CYCLONEDDS_URI to file://<repository>/deploy/dds/cyclonedds_loopback.xml");
}

// "127.0.0.1", "127.0.0.1:7410", "localhost", "[::1]:7410".
bool IsLoopbackAddress(const std::string& address) {
  return address.rfind("127.", 0) == 0 || address.rfind("localhost", 0) == 0 ||
         address == "::1" || address.rfind("[::1]", 0) == 0;
}

bool IsLoopbackInterface(const NetworkInterfaceSetting& interface) {
  if (interface.autodetermine) return false;
  if (!interface.address.empty() && !IsLoopbackAddress(interface.address)) return false;
  if (!interface.name.empty() && interface.name != "lo" && !IsLoopbackAddress(interface.name)) {
    return false;
  }
  return !interface.name.empty() || !interface.address.empty();
}

}  // namespace

Status CheckLoopbackOnly(const char* uri, int domain_id) {
  if (uri == nullptr || std::string(uri).empty()) {
    return Refuse("is not given (CYCLONEDDS_URI is unset: Cyclone would pick a network interface "
                  "itself and discover peers by multicast)");
  }
  Result<NetworkSettings> settings = ReadNetworkSettings(uri, domain_id);
  if (!settings.ok()) return Refuse("cannot be checked (" + settings.status().message() + ")");
  if (settings->interfaces.empty()) {
    return Refuse("selects no network interface (Cyclone would pick one itself)");
  }
  for (const NetworkInterfaceSetting& interface : settings->interfaces) {
    if (!IsLoopbackInterface(interface)) {
      return Refuse("selects network interface '" +
                    (interface.autodetermine ? std::string("autodetermine")
                                             : interface.name + interface.address) +
                    "' (only lo / 127.0.0.1 is allowed)");
    }
  }
  if (!settings->allow_multicast.has_value() || *settings->allow_multicast != "false") {
    return Refuse("does not set General/AllowMulticast to false (multicast discovery)");
  }
  for (const std::string& peer : settings->peers) {
    if (!IsLoopbackAddress(peer)) return Refuse("lists peer '" + peer + "' (not a loopback address)");
  }
  return Status::Ok();
}

}  // namespace placegraph::transport::cyclonedds
