// DDS Security end to end: the real placegraphd with the daemon's identity, robots and the CLI
// with theirs (deploy/security/make-test-pki.sh, run once per test binary), on both vendors and
// across them. What a fleet operator's security review checks: only authenticated robots ingest,
// a participant without a certificate neither reads nor writes, a robot cannot speak for the
// daemon nor for another robot, a revoked robot is refused, and the wire carries no plaintext map
// data.
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <thread>
#include <tuple>

#include <csignal>
#include <unistd.h>

#include <gtest/gtest.h>

#include "client/client.h"
#include "client/process/child_process.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/keyframe_factory.h"

namespace placegraph::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using transport::Vendor;

std::string VendorFlag(Vendor vendor) { return vendor == Vendor::kFastDds ? "fastdds" : "cyclonedds"; }

// Runs deploy/security/make-test-pki.sh with `args` (an output directory first).
bool MakeTestPki(const std::string& args) {
  const std::string command = std::string(std::getenv("PLACEGRAPH_SOURCE_DIR")) +
                              "/deploy/security/make-test-pki.sh " + args + " > /dev/null";
  return std::system(command.c_str()) == 0;
}

// The test PKI: made once for the binary, removed when it ends.
const std::string& Pki() {
  static const std::string dir = [] {
    const std::string out = process::MakeTempDir("placegraph-pki");
    EXPECT_TRUE(MakeTestPki(out + " robot-a robot-b"));
    std::atexit([] { process::RemoveTree(Pki()); });
    return out;
  }();
  return dir;
}

// The daemon identity of each vendor: its GUID sorts so that across vendors the Cyclone DDS
// participant begins the handshake (make-test-pki.sh, "Handshakes").
std::string DaemonIdentity(Vendor vendor) { return vendor == Vendor::kFastDds ? "daemon" : "daemon-cyclonedds"; }

transport::SecurityOptions Identity(const std::string& name, const std::string& pki = Pki()) {
  auto loaded = transport::LoadSecurityDirectory(pki + "/" + name);
  EXPECT_TRUE(loaded.ok()) << loaded.status().ToString();
  return loaded.ok() ? *loaded : transport::SecurityOptions{};
}

// Sums keyframes_stored over the status rows of `robot` ("" for all).
double Stored(const JsonValue& status, const std::string& robot) {
  double stored = 0;
  for (const JsonValue& row : status["robots"].array()) {
    if (robot.empty() || row["robot_id"].string() == robot) stored += row["keyframes_stored"].number();
  }
  return stored;
}

class Security : public ::testing::Test {
 protected:
  // The CLI runs on the daemon's vendor (SetCliVendor to cross). `pki_`: the PKI of the test.
  void StartDaemon(Vendor daemon, const std::string& map = "floor-1") {
    dir_ = process::MakeTempDir("placegraph-security");
    daemon_ = std::make_unique<DaemonProcess>(
        dir_, process::TestDomain(),
        std::vector<std::string>{"--dds", VendorFlag(daemon), "--security", pki_ + "/" + DaemonIdentity(daemon)});
    daemon_->SetCliVendor(VendorFlag(daemon));
    daemon_->SetCliSecurity(pki_ + "/operator");
    ASSERT_TRUE(daemon_->Start(seconds(30))) << daemon_->Log();
    process::RunResult created = daemon_->Cli({"map", "create", map});
    ASSERT_EQ(created.exit_code, 0) << created.err;
  }

  void TearDown() override {
    daemon_.reset();
    if (!HasFailure()) process::RemoveTree(dir_);
  }

  std::unique_ptr<Client> MakeClient(Vendor vendor, const std::string& identity) {
    ClientOptions options;
    options.vendor = vendor;
    options.domain_id = daemon_->domain();
    options.require_loopback = true;
    options.participant_name = identity.empty() ? "intruder" : identity;
    if (!identity.empty()) options.security = Identity("robots/" + identity, pki_);
    auto client = Client::Create(options);
    EXPECT_TRUE(client.ok()) << client.status().ToString();
    return client.ok() ? std::move(client).value() : nullptr;
  }

  // Publishes keyframes 1..count as `robot_id` and waits for their acknowledgement.
  void Ingest(Client& client, const std::string& robot_id, uint64_t count,
              const std::string& map = "floor-1") {
    for (uint64_t id = 1; id <= count; ++id) {
      ASSERT_TRUE(client.PublishKeyframe(MakeKeyframe(map, robot_id, id)).ok());
    }
    ASSERT_TRUE(client.WaitForAcks(seconds(30)).ok()) << daemon_->Log();
    EXPECT_EQ(client.LastAcked(map, robot_id), count);
  }

  std::string pki_ = Pki();
  std::string dir_;
  std::unique_ptr<DaemonProcess> daemon_;
};

class AuthenticatedRobot : public Security,
                           public ::testing::WithParamInterface<std::tuple<Vendor, Vendor>> {};

TEST_P(AuthenticatedRobot, IngestsAndTheOperatorSeesItsKeyframes) {
  const auto [daemon, robot] = GetParam();
  StartDaemon(daemon);
  daemon_->SetCliVendor(VendorFlag(robot));  // the operator on the robot's vendor, so it crosses too
  std::unique_ptr<Client> client = MakeClient(robot, "robot-a");
  ASSERT_NE(client, nullptr);
  std::atomic<int> events{0};
  ASSERT_TRUE(client->OnMapEvent([&](const core::MapEvent&) { ++events; }).ok());
  Ingest(*client, "robot-a", 20);
  // At least the map's creation (TRANSIENT_LOCAL), which may come after the acks.
  for (int i = 0; i < 100 && events.load() == 0; ++i) std::this_thread::sleep_for(milliseconds(100));
  EXPECT_GT(events.load(), 0);
  auto status = daemon_->CliJson({"status"});
  ASSERT_TRUE(status);
  EXPECT_EQ(Stored(*status, "robot-a"), 20);
  EXPECT_EQ((*status)["rejects_total"].number(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Vendors, AuthenticatedRobot,
    ::testing::Values(std::make_tuple(Vendor::kFastDds, Vendor::kFastDds),
                      std::make_tuple(Vendor::kCycloneDds, Vendor::kCycloneDds),
                      std::make_tuple(Vendor::kFastDds, Vendor::kCycloneDds),
                      std::make_tuple(Vendor::kCycloneDds, Vendor::kFastDds)),
    [](const auto& info) {
      return VendorFlag(std::get<0>(info.param)) + "_daemon_" + VendorFlag(std::get<1>(info.param)) +
             "_robot";
    });

class EachVendor : public Security, public ::testing::WithParamInterface<Vendor> {};

TEST_P(EachVendor, AParticipantWithoutCertificateNeitherMatchesReadsNorWrites) {
  StartDaemon(GetParam());
  // Alone in this process: Cyclone DDS takes one security configuration per domain and process.
  std::unique_ptr<Client> intruder = MakeClient(GetParam(), "");
  ASSERT_NE(intruder, nullptr);
  // The map's creation is a TRANSIENT_LOCAL map event an authenticated client gets (see above).
  std::atomic<int> events{0};
  ASSERT_TRUE(intruder->OnMapEvent([&](const core::MapEvent&) { ++events; }).ok());
  for (uint64_t id = 1; id <= 10; ++id) {
    ASSERT_TRUE(intruder->PublishKeyframe(MakeKeyframe("floor-1", "robot-x", id)).ok());
  }
  EXPECT_FALSE(intruder->WaitForAcks(seconds(4)).ok());
  EXPECT_EQ(intruder->LastAcked("floor-1", "robot-x"), 0u);
  EXPECT_EQ(intruder->transport().MatchedReaders(transport::Topic::kKeyframes), 0);
  EXPECT_EQ(events.load(), 0);
  auto status = daemon_->CliJson({"status"});
  ASSERT_TRUE(status);
  EXPECT_EQ(Stored(*status, ""), 0);
  EXPECT_EQ((*status)["keyframes_total"].number(), 0);
  // The CLI without a certificate gets no answer either.
  daemon_->SetCliSecurity("");
  EXPECT_EQ(daemon_->Cli({"status", "--timeout", "1500"}).exit_code, 2);
}

TEST_P(EachVendor, ARobotCertificateCannotPublishAcksOrServeQueries) {
  StartDaemon(GetParam());
  transport::TransportOptions options;
  options.domain_id = daemon_->domain();
  options.require_loopback = true;
  options.security = Identity("robots/robot-a");
  auto robot = transport::CreateTransport(GetParam(), options);
  ASSERT_TRUE(robot.ok()) << robot.status().ToString();
  core::Ack forged{"floor-1", "robot-b", 1000, 1000};
  EXPECT_FALSE((*robot)->Publish(forged).ok());
  EXPECT_FALSE((*robot)
                   ->Serve(transport::Service::kConfig,
                           [](const transport::Request&) { return transport::Reply(core::ConfigReply{}); })
                   .ok());
}

TEST_P(EachVendor, RobotACannotWriteAsRobotB) {
  StartDaemon(GetParam());
  std::unique_ptr<Client> robot_a = MakeClient(GetParam(), "robot-a");
  ASSERT_NE(robot_a, nullptr);
  for (uint64_t id = 1; id <= 5; ++id) {
    ASSERT_TRUE(robot_a->PublishKeyframe(MakeKeyframe("floor-1", "robot-b", id)).ok());
  }
  Ingest(*robot_a, "robot-a", 3);  // its own keyframes still go in
  std::optional<JsonValue> status;
  for (int i = 0; i < 50; ++i) {  // the rejects are counted as the samples come
    status = daemon_->CliJson({"status"});
    ASSERT_TRUE(status);
    if ((*status)["rejects_total"].number() >= 5) break;
    std::this_thread::sleep_for(milliseconds(100));
  }
  EXPECT_EQ(Stored(*status, "robot-b"), 0);
  EXPECT_EQ(Stored(*status, "robot-a"), 3);
  double mismatches = 0;
  for (const JsonValue& count : (*status)["reject_counts"].array()) {
    if (count["reason"].string() == "robot_identity_mismatch" && count["robot_id"].string() == "robot-b") {
      mismatches += count["count"].number();
    }
  }
  EXPECT_EQ(mismatches, 5);
  EXPECT_EQ((*status)["rejects_total"].number(), 5);
}

INSTANTIATE_TEST_SUITE_P(Vendors, EachVendor, ::testing::Values(Vendor::kFastDds, Vendor::kCycloneDds),
                         [](const auto& info) { return VendorFlag(info.param); });

// make-test-pki.sh --revoke: the daemon, restarted with the revocation list, refuses the robot's
// handshake, so nothing it sends after is stored; the operator (not revoked) still gets answers.
class RevokedRobot : public Security, public ::testing::WithParamInterface<Vendor> {};

TEST_P(RevokedRobot, IsRefusedByTheDaemonAndNothingItSendsIsStored) {
  pki_ = process::MakeTempDir("placegraph-pki-revoke");  // its own: revoking changes every identity
  ASSERT_TRUE(MakeTestPki(pki_ + " robot-c"));
  StartDaemon(GetParam());
  {
    std::unique_ptr<Client> robot = MakeClient(GetParam(), "robot-c");
    ASSERT_NE(robot, nullptr);
    Ingest(*robot, "robot-c", 3);
  }
  ASSERT_TRUE(daemon_->Stop().has_value());
  ASSERT_TRUE(MakeTestPki(pki_ + " --revoke robot-c"));
  ASSERT_TRUE(std::filesystem::exists(pki_ + "/" + DaemonIdentity(GetParam()) + "/identity_crl.pem"));
  // The robot keeps its identity as it was (a stolen one comes without the list).
  std::filesystem::remove(pki_ + "/robots/robot-c/identity_crl.pem");
  ASSERT_TRUE(daemon_->Start(seconds(30))) << daemon_->Log();
  std::unique_ptr<Client> revoked = MakeClient(GetParam(), "robot-c");
  ASSERT_NE(revoked, nullptr);
  for (uint64_t id = 4; id <= 10; ++id) {
    ASSERT_TRUE(revoked->PublishKeyframe(MakeKeyframe("floor-1", "robot-c", id)).ok());
  }
  EXPECT_FALSE(revoked->WaitForAcks(seconds(5)).ok());
  EXPECT_EQ(revoked->LastAcked("floor-1", "robot-c"), 0u);
  EXPECT_EQ(revoked->transport().MatchedReaders(transport::Topic::kKeyframes), 0);
  auto status = daemon_->CliJson({"status"});
  ASSERT_TRUE(status) << daemon_->Log();
  EXPECT_EQ(Stored(*status, "robot-c"), 3);
  EXPECT_EQ((*status)["rejects_total"].number(), 0);
  revoked.reset();
  daemon_.reset();
  process::RemoveTree(pki_);
}

INSTANTIATE_TEST_SUITE_P(Vendors, RevokedRobot, ::testing::Values(Vendor::kFastDds, Vendor::kCycloneDds),
                         [](const auto& info) { return VendorFlag(info.param); });

// tcpdump on the namespace's loopback while a robot ingests into a map with a telling id: with
// security the id never appears on the wire; without, it does (so the capture is known to work).
class Sniffer : public Security, public ::testing::WithParamInterface<Vendor> {
 protected:
  static constexpr const char* kMap = "secret-map-7f3a9c";

  // Bytes captured on lo while `robot` ingests 10 keyframes into kMap.
  std::string Capture(const std::string& identity) {
    const std::string pcap = dir_ + "/lo-" + (identity.empty() ? "plain" : identity) + ".pcap";
    process::ChildProcess tcpdump({"/usr/bin/tcpdump", "-i", "lo", "--immediate-mode", "-U", "-s", "0", "-w", pcap}, dir_ + "/tcpdump");
    // tcpdump writes the file's header once it listens on lo.
    for (int i = 0; i < 100 && !(std::filesystem::exists(pcap) && std::filesystem::file_size(pcap) >= 24); ++i) {
      std::this_thread::sleep_for(milliseconds(50));
    }
    std::this_thread::sleep_for(milliseconds(300));
    {
      std::unique_ptr<Client> robot = MakeClient(GetParam(), identity);
      if (robot == nullptr) return "";
      Ingest(*robot, identity.empty() ? "robot-a" : identity, 10, kMap);
    }
    std::this_thread::sleep_for(milliseconds(300));
    tcpdump.Signal(SIGINT);
    tcpdump.Wait(seconds(5));
    std::ifstream in(pcap, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
};

TEST_P(Sniffer, SeesNoPlaintextMapIdWithSecurity) {
  if (!std::filesystem::exists("/usr/bin/tcpdump")) GTEST_SKIP() << "tcpdump is not installed";
  if (geteuid() != 0) GTEST_SKIP() << "capturing on lo needs root (run_confined)";
  StartDaemon(GetParam(), kMap);
  const std::string secured = Capture("robot-a");
  ASSERT_GT(secured.size(), 10000u) << "the capture holds no traffic";
  EXPECT_EQ(secured.find(kMap), std::string::npos) << "the map id went over the wire in plaintext";
}

TEST_P(Sniffer, SeesThePlaintextMapIdWithoutSecurity) {
  if (!std::filesystem::exists("/usr/bin/tcpdump")) GTEST_SKIP() << "tcpdump is not installed";
  if (geteuid() != 0) GTEST_SKIP() << "capturing on lo needs root (run_confined)";
  dir_ = process::MakeTempDir("placegraph-security");
  daemon_ = std::make_unique<DaemonProcess>(
      dir_, process::TestDomain(), std::vector<std::string>{"--dds", VendorFlag(GetParam())});
  daemon_->SetCliVendor(VendorFlag(GetParam()));
  ASSERT_TRUE(daemon_->Start());
  ASSERT_EQ(daemon_->Cli({"map", "create", kMap}).exit_code, 0);
  EXPECT_NE(Capture("").find(kMap), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Vendors, Sniffer, ::testing::Values(Vendor::kFastDds, Vendor::kCycloneDds),
                         [](const auto& info) { return VendorFlag(info.param); });

}  // namespace
}  // namespace placegraph::testing
