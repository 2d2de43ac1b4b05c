#include "service/transport/fastdds/security_properties.h"

#include <string>

namespace placegraph::transport::fastdds {

void AddSecurityProperties(const SecurityOptions& security,
                           eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (!security.enabled()) return;
  auto& properties = qos.properties().properties();
  auto add = [&](const std::string& name, const std::string& value) {
    properties.emplace_back(name, value);
  };
  const std::string pki = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add(pki + "identity_ca", "file://" + security.identity_ca);
  add(pki + "identity_certificate", "file://" + security.identity_certificate);
  add(pki + "private_key", "file://" + security.private_key);
  if (!security.identity_crl.empty()) add(pki + "identity_crl", "file://" + security.identity_crl);
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add(access + "permissions_ca", "file://" + security.permissions_ca);
  add(access + "governance", "file://" + security.governance);
  add(access + "permissions", "file://" + security.permissions);
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace placegraph::transport::fastdds
