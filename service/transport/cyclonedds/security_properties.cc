#include "service/transport/cyclonedds/security_properties.h"

#include <string>

namespace placegraph::transport::cyclonedds {
namespace {

// Debian 12's libddsc0debian keeps the builtin plugins outside the default library path.
constexpr const char* kPluginDirectory = "/usr/lib/x86_64-linux-gnu/libddsc0debian/";

}  // namespace

void SetSecurityProperties(const SecurityOptions& security, dds_qos_t* qos) {
  if (!security.enabled()) return;
  auto set = [qos](const std::string& name, const std::string& value) {
    dds_qset_prop(qos, name.c_str(), value.c_str());
  };
  auto plugin = [&](const std::string& kind, const std::string& library, const std::string& init) {
    set("dds.sec." + kind + ".library.path", std::string(kPluginDirectory) + library);
    set("dds.sec." + kind + ".library.init", "init_" + init);
    set("dds.sec." + kind + ".library.finalize", "finalize_" + init);
  };
  plugin("auth", "libdds_security_auth.so", "authentication");
  set("dds.sec.auth.identity_ca", "file:" + security.identity_ca);
  set("dds.sec.auth.identity_certificate", "file:" + security.identity_certificate);
  set("dds.sec.auth.private_key", "file:" + security.private_key);
  if (!security.identity_crl.empty()) set("org.eclipse.cyclonedds.sec.auth.crl", "file:" + security.identity_crl);
  plugin("access", "libdds_security_ac.so", "access_control");
  set("dds.sec.access.permissions_ca", "file:" + security.permissions_ca);
  set("dds.sec.access.governance", "file:" + security.governance);
  set("dds.sec.access.permissions", "file:" + security.permissions);
  plugin("crypto", "libdds_security_crypto.so", "crypto");
}

}  // namespace placegraph::transport::cyclonedds
