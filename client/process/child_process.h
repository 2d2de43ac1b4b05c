// A real child process (placegraphd, the CLI, the simulator) for the integration tests, the
// benchmarks and placegraph-eval. Output goes to files; the destructor kills what still runs.
#ifndef PLACEGRAPH_CLIENT_PROCESS_CHILD_PROCESS_H_
#define PLACEGRAPH_CLIENT_PROCESS_CHILD_PROCESS_H_

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace placegraph::process {

class ChildProcess {
 public:
  // Starts argv[0] (a path) with argv; stdout and stderr go to `log_prefix`.out / .err.
  ChildProcess(std::vector<std::string> argv, std::string log_prefix);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool Running();
  void Signal(int signal_number);
  // Exit code, or 128 + signal; nullopt when still running after `timeout`.
  std::optional<int> Wait(std::chrono::milliseconds timeout);
  std::string Stdout() const;
  std::string Stderr() const;

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::string log_prefix_;
};

struct RunResult {
  int exit_code = -1;  // -1: did not finish in time (killed)
  std::string out;
  std::string err;
};

// Runs a command to completion (killed after `timeout`).
RunResult Run(std::vector<std::string> argv, const std::string& log_prefix,
              std::chrono::milliseconds timeout = std::chrono::seconds(30));

// Paths and ids a test needs: built binaries, a fresh temporary folder, its DDS domain.
std::string BinaryPath(const std::string& relative);  // under PLACEGRAPH_BINARY_DIR
std::string SourcePath(const std::string& relative);  // under PLACEGRAPH_SOURCE_DIR
std::string MakeTempDir(const std::string& name);     // removed by RemoveTree
void RemoveTree(const std::string& path);
int TestDomain(int offset = 0);  // PLACEGRAPH_TEST_DOMAIN + offset

}  // namespace placegraph::process

#endif  // PLACEGRAPH_CLIENT_PROCESS_CHILD_PROCESS_H_
