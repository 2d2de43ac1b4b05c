#include "client/process/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace placegraph::process {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string EnvOr(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, std::string log_prefix)
    : log_prefix_(std::move(log_prefix)) {
  const std::string out = log_prefix_ + ".out", err = log_prefix_ + ".err";
  pid_ = fork();
  if (pid_ == 0) {
    const int out_fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    const int null_fd = open("/dev/null", O_RDONLY);
    dup2(null_fd, 0);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
}

ChildProcess::~ChildProcess() {
  if (Running()) {
    Signal(SIGKILL);
    Wait(std::chrono::seconds(5));
  }
}

bool ChildProcess::Running() {
  if (exit_code_ || pid_ <= 0) return false;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == 0) return true;
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return false;
}

void ChildProcess::Signal(int signal_number) {
  if (Running()) kill(pid_, signal_number);
}

std::optional<int> ChildProcess::Wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (Running()) {
    if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return exit_code_;
}

std::string ChildProcess::Stdout() const { return ReadFile(log_prefix_ + ".out"); }
std::string ChildProcess::Stderr() const { return ReadFile(log_prefix_ + ".err"); }

// Every thread's stack of a process that hangs, when gdb is installed ("" otherwise): a rare
// hang is diagnosed from the one failed run instead of waited for again.
std::string StacksOf(pid_t pid, const std::string& log_prefix) {
  std::error_code ec;
  if (!std::filesystem::exists("/usr/bin/gdb", ec)) return "";
  ChildProcess gdb({"/usr/bin/gdb", "-batch", "-p", std::to_string(pid), "-ex", "thread apply all bt"},
                   log_prefix + "-stacks");
  if (!gdb.Wait(std::chrono::seconds(60))) {
    gdb.Signal(SIGKILL);
    gdb.Wait(std::chrono::seconds(5));
  }
  return gdb.Stdout();
}

RunResult Run(std::vector<std::string> argv, const std::string& log_prefix,
              std::chrono::milliseconds timeout) {
  ChildProcess p(std::move(argv), log_prefix);
  RunResult r;
  auto code = p.Wait(timeout);
  std::string stacks;
  if (!code) {
    stacks = StacksOf(p.pid(), log_prefix);
    p.Signal(SIGKILL);
    p.Wait(std::chrono::seconds(5));
  }
  r.exit_code = code.value_or(-1);
  r.out = p.Stdout();
  r.err = p.Stderr();
  if (!code) r.err += "\n[killed after " + std::to_string(timeout.count()) + " ms; its threads:]\n" + stacks;
  return r;
}

std::string BinaryPath(const std::string& relative) {
  return EnvOr("PLACEGRAPH_BINARY_DIR", ".") + "/" + relative;
}

std::string SourcePath(const std::string& relative) {
  return EnvOr("PLACEGRAPH_SOURCE_DIR", ".") + "/" + relative;
}

std::string MakeTempDir(const std::string& name) {
  std::string pattern = (std::filesystem::temp_directory_path() / (name + "-XXXXXX")).string();
  char* made = mkdtemp(pattern.data());
  return made ? std::string(made) : std::string();
}

void RemoveTree(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

int TestDomain(int offset) { return std::atoi(EnvOr("PLACEGRAPH_TEST_DOMAIN", "50").c_str()) + offset; }

}  // namespace placegraph::process
