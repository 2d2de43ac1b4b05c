// PrintedReply: what a command prints for a given reply and command line, without a daemon;
// ParsedFlags: that command line's flags. The command tests check tables and --json with them.
#ifndef PLACEGRAPH_CLIENT_CLI_PRINTED_REPLY_H_
#define PLACEGRAPH_CLIENT_CLI_PRINTED_REPLY_H_

#include <cassert>
#include <sstream>
#include <string>
#include <vector>

#include "client/cli/command_interface.h"
#include "client/cli/command_runner.h"

namespace placegraph::cli {

// `args` are the flags and positional arguments after the command words, as a user types them.
inline options::Flags ParsedFlags(const CommandInterface& command, const std::vector<std::string>& args) {
  options::Flags flags;
  DefineCommonFlags(&flags);
  command.DefineFlags(&flags);
  const Status parsed = flags.Parse(args);
  assert(parsed.ok() && "test command line does not parse");
  (void)parsed;
  return flags;
}

inline std::string PrintedReply(const CommandInterface& command, const core::MapQueryReply& reply,
                                const std::vector<std::string>& args) {
  const options::Flags flags = ParsedFlags(command, args);
  std::ostringstream out;
  command.Print(reply, flags, flags.GetBool("json"), out);
  return out.str();
}

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_PRINTED_REPLY_H_
