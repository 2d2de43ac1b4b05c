// PrintedReply: what a command prints for a given reply and command line, without a daemon;
// ParsedFlags: that command line's flags; Typed: a command as its QueryCommand. The command tests check tables and --json with them.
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

// `command` as the QueryCommand of `Reply` it is (a command test knows which reply it prints).
template <typename Reply = core::MapQueryReply>
const QueryCommand<Reply>& Typed(const CommandInterface& command) {
  const auto* typed = dynamic_cast<const QueryCommand<Reply>*>(&command);
  assert(typed != nullptr && "the command prints another reply type");
  return *typed;
}

template <typename Reply>
std::string PrintedReply(const CommandInterface& command, const Reply& reply,
                         const std::vector<std::string>& args) {
  const options::Flags flags = ParsedFlags(command, args);
  std::ostringstream out;
  Typed<Reply>(command).Print(reply, flags, flags.GetBool("json"), out);
  return out.str();
}

// A map_query command's output (`reply` may be written `{}`).
inline std::string PrintedReply(const CommandInterface& command, const core::MapQueryReply& reply,
                                const std::vector<std::string>& args) {
  return PrintedReply<core::MapQueryReply>(command, reply, args);
}

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_PRINTED_REPLY_H_
