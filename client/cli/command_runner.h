// RunCommandLine: the whole life of one `placegraph` invocation, from argv to exit code.
// main.cc calls it with the list of commands; tests call it with their own streams.
#ifndef PLACEGRAPH_CLIENT_CLI_COMMAND_RUNNER_H_
#define PLACEGRAPH_CLIENT_CLI_COMMAND_RUNNER_H_

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "client/cli/command_interface.h"
#include "service/options/flags.h"

namespace placegraph::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitServiceError = 1;  // the service (or the local client) reported an error
inline constexpr int kExitNoAnswerOrUsage = 2;  // no placegraphd answered in time, or bad usage

// Declares the flags every command takes: --domain, --dds, --timeout, --json, --help.
void DefineCommonFlags(options::Flags* flags);

// Picks the command named by the first words of `args` (argv without the program name), parses
// its flags, asks placegraphd and prints the reply on `out`. Errors and usage go to `err` as
// "placegraph: <message>". Returns kExitOk, kExitServiceError or kExitNoAnswerOrUsage.
int RunCommandLine(const std::vector<std::unique_ptr<CommandInterface>>& commands,
                   const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_COMMAND_RUNNER_H_
