// The settings of a Cyclone DDS configuration (CYCLONEDDS_URI) that decide which interfaces and
// addresses a participant uses. The loopback guard reads them before any participant exists.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_NETWORK_SETTINGS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_NETWORK_SETTINGS_H_

#include <optional>
#include <string>
#include <vector>

#include "service/core/status.h"

namespace placegraph::transport::cyclonedds {

struct NetworkInterfaceSetting {
  std::string name;            // NetworkInterface@name (or the old NetworkInterfaceAddress text)
  std::string address;         // NetworkInterface@address
  bool autodetermine = false;  // NetworkInterface@autodetermine="true": Cyclone picks one itself
};

struct NetworkSettings {
  std::vector<NetworkInterfaceSetting> interfaces;  // General/Interfaces, in order
  std::optional<std::string> allow_multicast;       // the last General/AllowMulticast text
  std::vector<std::string> peers;                   // Discovery/Peers/Peer@address
};

// Reads the settings that apply to `domain_id` from `uri`, as Cyclone interprets CYCLONEDDS_URI:
// XML given inline (starting with '<') or a comma-separated list of files ("file://PATH" or a
// plain path), later ones overriding earlier ones; a <Domain> element counts when its id is
// absent, "any" or `domain_id`. Element names are compared without case, as Cyclone does.
// kFailedPrecondition when a file cannot be read or the XML is not well formed.
Result<NetworkSettings> ReadNetworkSettings(const std::string& uri, int domain_id);

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_NETWORK_SETTINGS_H_
