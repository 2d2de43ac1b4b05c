#include "client/cli/program_beside.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace placegraph::cli {

std::string PathBeside(const std::string& program) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return program;  // execvp below then looks on PATH
  return (self.parent_path() / program).string();
}

void ExecBeside(const std::string& program, const std::vector<std::string>& args, std::ostream& err) {
  const std::string path = PathBeside(program);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  // What this process printed so far must come out before the new program's output.
  std::cout.flush();
  std::cerr.flush();
  execvp(path.c_str(), argv.data());
  err << "placegraph: cannot run " << path << ": " << std::strerror(errno) << "\n";
}

}  // namespace placegraph::cli
