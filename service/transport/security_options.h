// DDS Security as one vendor-neutral description: the six files of the OMG builtin plugins
// (PKI-DH, Access-Permissions, AES-GCM-GMAC). Daemon, CLI, simulator and benchmarks load it from
// a `--security DIR`; each vendor adapter maps it to its own participant properties.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_SECURITY_OPTIONS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_SECURITY_OPTIONS_H_

#include <string>

#include "service/core/status.h"

namespace placegraph::transport {

struct SecurityOptions {
  // Absolute paths; all empty: security off (the default, and the behaviour without --security).
  std::string identity_ca;           // PEM: the CA that signed every participant's certificate
  std::string identity_certificate;  // PEM: this participant's X.509 certificate
  std::string private_key;           // PEM: its private key
  std::string permissions_ca;        // PEM: the CA that signed governance and permissions
  std::string governance;            // S/MIME-signed governance XML (.p7s)
  std::string permissions;           // S/MIME-signed permissions XML of this identity (.p7s)
  // Optional PEM: the identity CA's revocation list. Both vendors refuse to authenticate a
  // participant whose certificate it lists (make-test-pki.sh --revoke writes it).
  std::string identity_crl;
  // The certificate subject's CN. A robot's writers publish in the DDS partition of this name
  // (its permissions allow no other), which is how the daemon tells who wrote a sample.
  std::string identity_name;

  // True when any file is given.
  bool enabled() const;
  // OK when security is off, or when every file is given and readable; otherwise names the
  // first one missing (a half-configured setup is refused, never run without security).
  Status Validate() const;
};

// The files of one identity directory, as deploy/security/make-test-pki.sh writes them:
// identity_ca.pem, identity.pem, identity_key.pem, permissions_ca.pem, governance.p7s,
// permissions.p7s, and identity_crl.pem when present. Errors: kInvalidArgument naming the directory and the file missing or
// unreadable, or a certificate without a subject CN.
Result<SecurityOptions> LoadSecurityDirectory(const std::string& directory);

// The CN of the subject of the PEM certificate at `path`. kInvalidArgument when it cannot be
// read or has no CN.
Result<std::string> CertificateCommonName(const std::string& path);

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_SECURITY_OPTIONS_H_
