// The fault benchmark's own network: a fresh network namespace holding only `lo`, entered by the
// whole process before any DDS participant exists, and the faults it injects there (nftables
// UDP drop rules, `tc tbf` rate limits, the link set down). Nothing reaches a real interface, and
// the namespace and its rules vanish with the last process in it.
#ifndef PLACEGRAPH_BENCH_FAULTS_PRIVATE_NETWORK_H_
#define PLACEGRAPH_BENCH_FAULTS_PRIVATE_NETWORK_H_

#include <cstdint>
#include <string>
#include <vector>

#include "service/core/status.h"

namespace placegraph::bench {

class PrivateNetwork {
 public:
  // unshare(CLONE_NEWNET) for this process (children inherit it), `lo` up, and a check that `lo`
  // is the only interface; the tools' output goes under `work_dir`. Call from main before any
  // thread starts. Errors: kFailedPrecondition without root, kInternal when `ip` fails.
  static Result<PrivateNetwork> Enter(const std::string& work_dir);

  // Drops `percent` % of UDP datagrams (each datagram on lo passes the output hook once) by an
  // nftables `numgen random mod 100 < percent` rule, replacing any earlier one; 0 removes it.
  Status SetUdpLoss(int percent);
  // Datagrams the current loss rule dropped so far (0 without one).
  uint64_t DroppedDatagrams();
  // `tc tbf` on lo at `kbit_per_s` (0 removes it).
  Status SetRateLimit(int kbit_per_s);
  // `ip link set lo down` (false) or up (true): every datagram is lost while down.
  Status SetLinkUp(bool up);

 private:
  explicit PrivateNetwork(std::string work_dir) : work_dir_(std::move(work_dir)) {}
  Status RunTool(std::vector<std::string> argv, std::string* out = nullptr);

  std::string work_dir_;
  int runs_ = 0;
};

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_FAULTS_PRIVATE_NETWORK_H_
