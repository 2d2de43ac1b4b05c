// A placegraphd a benchmark starts on its own database and DDS domain, with a client that has had
// an answer from it; bench/route and bench/localize_dds time their round trips through it.
#ifndef PLACEGRAPH_BENCH_COMMON_SERVED_DAEMON_H_
#define PLACEGRAPH_BENCH_COMMON_SERVED_DAEMON_H_

#include <memory>
#include <string>
#include <vector>

#include "client/client.h"
#include "client/process/child_process.h"
#include "service/core/status.h"

namespace placegraph::bench {

struct ServedDaemon {
  std::unique_ptr<process::ChildProcess> process;
  std::unique_ptr<Client> client;
  // SIGTERM, then waits for it to exit (the client goes first).
  ~ServedDaemon();
};

// Starts `daemon` --db `db` --domain `domain` --dds `vendor` --loopback-only --log-level warning
// plus `extra_args`, logs under `log_prefix`, and waits up to 30 s until a status query answers.
// Errors: the client's, kUnavailable when placegraphd exited (its stderr), kTimeout.
Result<std::unique_ptr<ServedDaemon>> StartServedDaemon(const std::string& daemon, const std::string& db, int domain,
                                                       transport::Vendor vendor, const std::vector<std::string>& extra_args,
                                                       const std::string& log_prefix, const std::string& participant_name);

// The placegraphd of the build tree the running benchmark belongs to (bench/X/ beside service/daemon/).
std::string BuiltDaemonPath();

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_COMMON_SERVED_DAEMON_H_
