#include "client/cli/command_runner.h"

#include <algorithm>
#include <sstream>

#include "client/cli/program_beside.h"
#include "service/transport/transport_interface.h"

namespace placegraph::cli {
namespace {

constexpr int64_t kMaxDomainId = 232;  // the highest domain id DDS maps to UDP ports
constexpr int64_t kMaxTimeoutMs = 3'600'000;

std::vector<std::string> SplitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

// The command whose words start `args`, preferring the longest name; nullptr when none.
const CommandInterface* FindCommand(const std::vector<std::unique_ptr<CommandInterface>>& commands,
                                    const std::vector<std::string>& args, size_t* word_count) {
  const CommandInterface* best = nullptr;
  *word_count = 0;
  for (const auto& command : commands) {
    const std::vector<std::string> words = SplitWords(command->name());
    if (words.size() > args.size() || words.size() <= *word_count) continue;
    if (std::equal(words.begin(), words.end(), args.begin())) {
      best = command.get();
      *word_count = words.size();
    }
  }
  return best;
}

std::string GlobalUsage(const std::vector<std::unique_ptr<CommandInterface>>& commands) {
  size_t width = 0;
  for (const auto& command : commands) width = std::max(width, command->synopsis().size());
  std::ostringstream out;
  out << "usage: placegraph COMMAND [flags]\n\n"
      << "Asks placegraphd, over DDS, about its maps and the robots feeding them.\n\n"
      << "commands:\n";
  for (const auto& command : commands) {
    const std::string synopsis = command->synopsis();
    out << "  " << synopsis << std::string(width - synopsis.size() + 2, ' ') << command->summary()
        << "\n";
  }
  options::Flags common;
  DefineCommonFlags(&common);
  out << "\nflags every command takes:\n"
      << common.Describe()
      << "\nexit status: 0 success, 1 the service answered with an error, 2 no placegraphd "
         "answered or bad usage.\n"
      << "'placegraph COMMAND --help' shows a command's own flags.\n";
  return out.str();
}

std::string CommandUsage(const CommandInterface& command, const options::Flags& flags) {
  return "usage: placegraph " + command.synopsis() + " [flags]\n\n" + command.summary() +
         "\n\nflags:\n" + flags.Describe();
}

// Positional arguments against what the command names; a usage error says what is wrong.
Status CheckPositional(const CommandInterface& command, const options::Flags& flags) {
  const std::vector<std::string> names = command.positional_names();
  const std::vector<std::string>& given = flags.positional();
  if (given.size() < names.size()) {
    return InvalidArgument(command.name() + " needs " + names[given.size()]);
  }
  if (given.size() > names.size()) {
    return InvalidArgument("unexpected argument '" + given[names.size()] + "'");
  }
  for (size_t i = 0; i < names.size(); ++i) {
    if (given[i].empty()) return InvalidArgument(names[i] + " must not be empty");
  }
  return Status::Ok();
}

Result<ClientOptions> ClientOptionsFromFlags(const options::Flags& flags) {
  Result<transport::Vendor> vendor = transport::ParseVendor(flags.GetString("dds"));
  if (!vendor.ok()) return vendor.status();
  ClientOptions options;
  options.vendor = *vendor;
  options.domain_id = static_cast<int>(flags.GetInt("domain"));
  options.request_timeout = std::chrono::milliseconds(flags.GetInt("timeout"));
  options.participant_name = "placegraph-cli";
  options.robot_feedback = false;  // a query asks; it publishes nothing to be acknowledged
  if (const std::string& dir = flags.GetString("security"); !dir.empty()) {
    Result<transport::SecurityOptions> security = transport::LoadSecurityDirectory(dir);
    if (!security.ok()) return security.status();
    options.security = std::move(*security);
  }
  if (Status s = options.Validate(); !s.ok()) return s;
  return options;
}

int UsageError(const std::string& message, const std::string& usage, std::ostream& err) {
  err << "placegraph: " << message << "\n\n" << usage;
  return kExitNoAnswerOrUsage;
}

std::string ErrorText(const Status& status) {
  return status.message().empty() ? status.ToString() : status.message();
}

}  // namespace

int ReportFailure(const Status& status, bool treated_as_success, const ClientOptions& options,
                  std::ostream& err) {
  if (status.code() == ErrorCode::kTimeout) {
    err << "placegraph: no placegraphd answered on domain " << options.domain_id << " within "
        << options.request_timeout.count() << " ms (is it running? same --domain/--dds?)\n";
    return kExitNoAnswerOrUsage;
  }
  if (status.ok() || treated_as_success) return kExitOk;
  err << "placegraph: " << ErrorText(status) << "\n";
  return kExitServiceError;
}

void DefineCommonFlags(options::Flags* flags) {
  flags->DefineInt("domain", 0, 0, kMaxDomainId, "N", "DDS domain id of placegraphd");
  flags->DefineChoice("dds", "fastdds", {"fastdds", "cyclonedds"}, "DDS implementation");
  flags->DefineInt("timeout", 3000, 1, kMaxTimeoutMs, "MS",
                   "how long to wait for placegraphd's answer, in milliseconds");
  flags->DefineString("security", "", "DIR",
                      "DDS Security identity directory (the operator's); empty: no DDS Security");
  flags->DefineBool("json", "print one JSON object instead of tables");
  flags->DefineBool("help", "show this help");
}

int RunCommandLine(const std::vector<std::unique_ptr<CommandInterface>>& commands,
                   const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) return UsageError("no command given", GlobalUsage(commands), err);
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    out << GlobalUsage(commands);
    return kExitOk;
  }
  size_t word_count = 0;
  const CommandInterface* command = FindCommand(commands, args, &word_count);
  if (command == nullptr) {
    for (const auto& candidate : commands) {
      const std::string name = candidate->name();
      if (SplitWords(name).front() == args[0] && name != args[0]) {
        return UsageError(
            "'" + args[0] + "' needs a subcommand, as in: placegraph " + candidate->synopsis(),
            GlobalUsage(commands), err);
      }
    }
    return UsageError("unknown command '" + args[0] + "'", GlobalUsage(commands), err);
  }

  if (const std::string program = command->program(); !program.empty()) {
    ExecBeside(program, args, err);
    return kExitNoAnswerOrUsage;
  }
  options::Flags flags;
  command->DefineFlags(&flags);  // first, so a command's help lists its own flags on top
  DefineCommonFlags(&flags);
  const Status parsed =
      flags.Parse({args.begin() + static_cast<ptrdiff_t>(word_count), args.end()});
  if (!parsed.ok()) return UsageError(parsed.message(), CommandUsage(*command, flags), err);
  if (flags.GetBool("help")) {
    out << CommandUsage(*command, flags);
    return kExitOk;
  }
  for (const Status& check : {CheckPositional(*command, flags), command->CheckArguments(flags)}) {
    if (!check.ok()) return UsageError(check.message(), CommandUsage(*command, flags), err);
  }
  Result<ClientOptions> options = ClientOptionsFromFlags(flags);
  if (!options.ok())
    return UsageError(options.status().message(), CommandUsage(*command, flags), err);

  Result<std::unique_ptr<Client>> client = Client::Create(*options);
  if (!client.ok()) {
    err << "placegraph: cannot start the DDS client: " << ErrorText(client.status()) << "\n";
    return kExitServiceError;
  }
  return command->Execute(**client, *options, flags, out, err);
}

}  // namespace placegraph::cli
