#include "service/transport/security_options.h"

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace placegraph::transport {
namespace {

namespace fs = std::filesystem;

// A PKI made once for this test binary by the real script (openssl), removed at exit.
class SecurityDirectory : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(fs::temp_directory_path() / ("pg-sec-opt-" + std::to_string(getpid())));
    const char* source = std::getenv("PLACEGRAPH_SOURCE_DIR");
    ASSERT_NE(source, nullptr);
    const std::string command = std::string(source) +
                                "/deploy/security/make-test-pki.sh " + root_->string() +
                                " robot-7 > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  static fs::path* root_;
};
fs::path* SecurityDirectory::root_ = nullptr;

TEST(SecurityOptions, NoFileMeansSecurityOff) {
  SecurityOptions options;
  EXPECT_FALSE(options.enabled());
  EXPECT_TRUE(options.Validate().ok());
}

TEST_F(SecurityDirectory, LoadsEveryFileAndTheCertificatesName) {
  Result<SecurityOptions> options = LoadSecurityDirectory((*root_ / "robots/robot-7").string());
  ASSERT_TRUE(options.ok()) << options.status().ToString();
  EXPECT_TRUE(options->enabled());
  EXPECT_TRUE(options->Validate().ok());
  EXPECT_EQ(options->identity_name, "robot-7");
  EXPECT_TRUE(fs::path(options->governance).is_absolute());
}

TEST_F(SecurityDirectory, AMissingFileIsNamed) {
  const fs::path copy = *root_ / "half";
  fs::copy(*root_ / "operator", copy);
  fs::remove(copy / "permissions.p7s");
  Result<SecurityOptions> options = LoadSecurityDirectory(copy.string());
  ASSERT_FALSE(options.ok());
  EXPECT_NE(options.status().message().find("permissions.p7s"), std::string::npos)
      << options.status().message();
}

TEST_F(SecurityDirectory, HalfConfiguredOptionsAreRefusedNamingWhatIsMissing) {
  Result<SecurityOptions> options = LoadSecurityDirectory((*root_ / "daemon").string());
  ASSERT_TRUE(options.ok());
  options->private_key.clear();
  const Status valid = options->Validate();
  ASSERT_FALSE(valid.ok());
  EXPECT_NE(valid.message().find("identity_key.pem"), std::string::npos) << valid.message();
}

TEST_F(SecurityDirectory, ARevocationListIsLoadedOnceTheScriptRevokes) {
  Result<SecurityOptions> before = LoadSecurityDirectory((*root_ / "daemon").string());
  ASSERT_TRUE(before.ok());
  EXPECT_TRUE(before->identity_crl.empty());
  const std::string command = std::string(std::getenv("PLACEGRAPH_SOURCE_DIR")) +
                              "/deploy/security/make-test-pki.sh " + root_->string() + " --revoke robot-7 > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  for (const char* identity : {"daemon", "daemon-cyclonedds", "operator", "robots/robot-7"}) {
    Result<SecurityOptions> after = LoadSecurityDirectory((*root_ / identity).string());
    ASSERT_TRUE(after.ok()) << after.status().ToString();
    EXPECT_EQ(after->identity_crl, (*root_ / identity / "identity_crl.pem").string()) << identity;
    EXPECT_TRUE(after->Validate().ok());
  }
}

TEST_F(SecurityDirectory, AnUnreadableRevocationListIsRefused) {
  Result<SecurityOptions> options = LoadSecurityDirectory((*root_ / "operator").string());
  ASSERT_TRUE(options.ok());
  options->identity_crl = "/nonexistent/identity_crl.pem";
  const Status valid = options->Validate();
  ASSERT_FALSE(valid.ok());
  EXPECT_NE(valid.message().find("revocation list"), std::string::npos) << valid.message();
}

TEST(SecurityOptions, AMissingDirectoryIsRefused) {
  EXPECT_FALSE(LoadSecurityDirectory("/nonexistent/placegraph-security").ok());
}

}  // namespace
}  // namespace placegraph::transport
