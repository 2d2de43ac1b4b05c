// Running another program of the CLI, from the directory `placegraph` itself was started from.
#ifndef PLACEGRAPH_CLIENT_CLI_PROGRAM_BESIDE_H_
#define PLACEGRAPH_CLIENT_CLI_PROGRAM_BESIDE_H_

#include <ostream>
#include <string>
#include <vector>

namespace placegraph::cli {

// `program` in the directory of /proc/self/exe: the build tree and an install keep them together.
std::string PathBeside(const std::string& program);

// Replaces this process with PathBeside(program) `args`...; returns only when that cannot start,
// after writing why on `err` ("placegraph: cannot run ...").
void ExecBeside(const std::string& program, const std::vector<std::string>& args, std::ostream& err);

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_PROGRAM_BESIDE_H_
