#include "service/transport/security_options.h"

#include <filesystem>
#include <fstream>
#include <memory>
#include <utility>

#include <openssl/pem.h>
#include <openssl/x509.h>

namespace placegraph::transport {
namespace {

struct SecurityFile {
  std::string SecurityOptions::*field;
  const char* file_name;  // in an identity directory
  const char* what;
};

constexpr SecurityFile kFiles[] = {
    {&SecurityOptions::identity_ca, "identity_ca.pem", "the identity CA certificate"},
    {&SecurityOptions::identity_certificate, "identity.pem", "this participant's certificate"},
    {&SecurityOptions::private_key, "identity_key.pem", "this participant's private key"},
    {&SecurityOptions::permissions_ca, "permissions_ca.pem", "the permissions CA certificate"},
    {&SecurityOptions::governance, "governance.p7s", "the signed governance document"},
    {&SecurityOptions::permissions, "permissions.p7s", "the signed permissions document"},
};

constexpr const char* kRevocationListFile = "identity_crl.pem";  // optional

bool Readable(const std::string& path) {
  std::ifstream in(path);
  return in.good() && std::filesystem::is_regular_file(path);
}

}  // namespace

bool SecurityOptions::enabled() const {
  for (const SecurityFile& file : kFiles) {
    if (!(this->*file.field).empty()) return true;
  }
  return false;
}

Status SecurityOptions::Validate() const {
  if (!enabled()) return Status::Ok();
  for (const SecurityFile& file : kFiles) {
    const std::string& path = this->*file.field;
    if (path.empty()) {
      return InvalidArgument(std::string("security is half configured: ") + file.what + " (" +
                             file.file_name + ") is not given");
    }
    if (!Readable(path)) {
      return InvalidArgument(std::string("security: ") + file.what + " " + path +
                             " cannot be read");
    }
  }
  if (!identity_crl.empty() && !Readable(identity_crl)) {
    return InvalidArgument("security: the certificate revocation list " + identity_crl + " cannot be read");
  }
  return Status::Ok();
}

Result<std::string> CertificateCommonName(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "r"), &std::fclose);
  if (!file) return InvalidArgument("security: certificate " + path + " cannot be read");
  std::unique_ptr<X509, void (*)(X509*)> certificate(
      PEM_read_X509(file.get(), nullptr, nullptr, nullptr), &X509_free);
  if (!certificate) return InvalidArgument("security: " + path + " is not a PEM certificate");
  char name[256] = {};
  const int length = X509_NAME_get_text_by_NID(X509_get_subject_name(certificate.get()),
                                               NID_commonName, name, sizeof(name));
  if (length <= 0) return InvalidArgument("security: certificate " + path + " has no subject CN");
  return std::string(name, static_cast<size_t>(length));
}

Result<SecurityOptions> LoadSecurityDirectory(const std::string& directory) {
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) {
    return InvalidArgument("security directory " + directory + " does not exist");
  }
  const std::filesystem::path root = std::filesystem::absolute(directory, error);
  SecurityOptions options;
  for (const SecurityFile& file : kFiles) {
    const std::string path = (root / file.file_name).lexically_normal().string();
    if (!Readable(path)) {
      return InvalidArgument("security directory " + directory + " lacks " + file.file_name +
                             " (" + file.what + ")");
    }
    options.*file.field = path;
  }
  const std::string crl = (root / kRevocationListFile).lexically_normal().string();
  if (std::filesystem::exists(crl, error)) options.identity_crl = crl;
  Result<std::string> name = CertificateCommonName(options.identity_certificate);
  if (!name.ok()) return name.status();
  options.identity_name = std::move(*name);
  return options;
}

}  // namespace placegraph::transport
