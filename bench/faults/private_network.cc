#include "bench/faults/private_network.h"

#include <sched.h>

#include <chrono>
#include <fstream>
#include <regex>

#include "client/process/child_process.h"

namespace placegraph::bench {
namespace {

constexpr char kLossTable[] = "placegraph_faults";

}  // namespace

Result<PrivateNetwork> PrivateNetwork::Enter(const std::string& work_dir) {
  if (unshare(CLONE_NEWNET) != 0) {
    return FailedPrecondition("unshare(CLONE_NEWNET) refused: the fault benchmark needs root");
  }
  PrivateNetwork network(work_dir);
  if (Status s = network.RunTool({"/usr/sbin/ip", "link", "set", "lo", "up"}); !s.ok()) return s;
  std::string links;
  if (Status s = network.RunTool({"/usr/sbin/ip", "-o", "link", "show"}, &links); !s.ok()) return s;
  const std::regex name(R"((^|\n)\d+: ([^:@]+))");
  for (auto it = std::sregex_iterator(links.begin(), links.end(), name); it != std::sregex_iterator(); ++it) {
    if ((*it)[2] != "lo") return Internal("the private namespace holds " + std::string((*it)[2]) + " beside lo");
  }
  return network;
}

Status PrivateNetwork::RunTool(std::vector<std::string> argv, std::string* out) {
  const std::string what = argv[0] + " " + (argv.size() > 1 ? argv[1] : "");
  process::RunResult r =
      process::Run(std::move(argv), work_dir_ + "/tool-" + std::to_string(++runs_ % 4), std::chrono::seconds(10));
  if (out != nullptr) *out = r.out;
  if (r.exit_code != 0) return Internal(what + " failed (exit " + std::to_string(r.exit_code) + "): " + r.err);
  return Status::Ok();
}

Status PrivateNetwork::SetUdpLoss(int percent) {
  // Declaring the table first makes the delete succeed whether or not a rule was there.
  std::string script = std::string("table inet ") + kLossTable + " {}\ndelete table inet " + kLossTable + "\n";
  if (percent > 0) {
    script += std::string("table inet ") + kLossTable + " {\n  chain output {\n" +
              "    type filter hook output priority 0;\n    meta l4proto udp numgen random mod 100 < " +
              std::to_string(percent) + " counter drop\n  }\n}\n";
  }
  const std::string path = work_dir_ + "/loss.nft";
  std::ofstream(path) << script;
  return RunTool({"/usr/sbin/nft", "-f", path});
}

uint64_t PrivateNetwork::DroppedDatagrams() {
  std::string listed;
  if (!RunTool({"/usr/sbin/nft", "list", "table", "inet", kLossTable}, &listed).ok()) return 0;
  std::smatch m;
  if (!std::regex_search(listed, m, std::regex(R"(counter packets (\d+))"))) return 0;
  return std::stoull(m[1]);
}

Status PrivateNetwork::SetRateLimit(int kbit_per_s) {
  if (kbit_per_s <= 0) {
    RunTool({"/usr/sbin/tc", "qdisc", "del", "dev", "lo", "root"});  // fails when none is set: fine
    return Status::Ok();
  }
  return RunTool({"/usr/sbin/tc", "qdisc", "replace", "dev", "lo", "root", "tbf", "rate",
                  std::to_string(kbit_per_s) + "kbit", "burst", "64kb", "latency", "200ms"});
}

Status PrivateNetwork::SetLinkUp(bool up) { return RunTool({"/usr/sbin/ip", "link", "set", "lo", up ? "up" : "down"}); }

}  // namespace placegraph::bench
