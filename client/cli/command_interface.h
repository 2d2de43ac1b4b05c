// CommandInterface: one `placegraph` subcommand (status, maps, map create, keyframes, places, render,
// config, junctions). The command runner picks one from the command line, then drives it through these steps.
#ifndef PLACEGRAPH_CLIENT_CLI_COMMAND_INTERFACE_H_
#define PLACEGRAPH_CLIENT_CLI_COMMAND_INTERFACE_H_

#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "client/client.h"
#include "service/core/queries.h"
#include "service/core/status.h"
#include "service/options/flags.h"

namespace placegraph::cli {

class CommandInterface {
 public:
  virtual ~CommandInterface() = default;

  // The words that select the command, space-separated ("map create").
  virtual std::string name() const = 0;
  // How the command is called, for usage text ("keyframes --map M --robot R [--tail N]").
  virtual std::string synopsis() const = 0;
  // One line saying what the command shows or does.
  virtual std::string summary() const = 0;
  // Non-empty: the program beside `placegraph` that runs this command (the runner execs it with
  // the same arguments before parsing them; image_commands.h says why).
  virtual std::string program() const { return ""; }
  // Names of the positional arguments the command requires, in order ({"NAME"}); the runner
  // rejects a command line with fewer or more.
  virtual std::vector<std::string> positional_names() const { return {}; }

  // Declares the command's own flags; the runner has already declared the common ones.
  virtual void DefineFlags(options::Flags* flags) const {}
  // Checks flag values before any DDS participant starts. A non-OK status is a usage error (exit
  // 2) and its message is shown to the user.
  virtual Status CheckArguments(const options::Flags& flags) const { return Status::Ok(); }

  // Asks placegraphd through `client` and reports: the reply on `out`, a failure on `err` as
  // "placegraph: <message>". Returns the exit code. QueryCommand implements it for each reply type.
  virtual int Execute(Client& client, const ClientOptions& options, const options::Flags& flags,
                      std::ostream& out, std::ostream& err) const = 0;
};

// 0 when `status` is OK or `treated_as_success`; otherwise writes why on `err` (a timeout names
// the domain and vendor to check) and returns the exit code (2 for no answer, 1 otherwise).
int ReportFailure(const Status& status, bool treated_as_success, const ClientOptions& options,
                  std::ostream& err);

// A command that asks one query service and prints its reply of type `Reply` (a core reply with a
// `status`): what every command is, whichever service it asks.
template <typename Reply>
class QueryCommand : public CommandInterface {
 public:
  // Asks placegraphd; blocks up to the client's request timeout. Returns what the client returned.
  virtual Result<Reply> Query(Client& client, const options::Flags& flags) const = 0;
  // Makes the files the command produces from the reply, before Print() (render: the PNG). A
  // non-OK status is an error (exit 1): its message is shown and nothing is printed.
  virtual Status WriteFiles(const Reply& reply, const options::Flags& flags) const {
    return Status::Ok();
  }
  // Error codes the command reports as success (map create: kAlreadyExists); the runner then
  // passes Print() a reply whose status holds that error.
  virtual bool TreatsAsSuccess(ErrorCode code) const { return false; }

  // Writes the reply on `out`: aligned tables, or exactly one JSON object and a newline when
  // `json` is set.
  virtual void Print(const Reply& reply, const options::Flags& flags, bool json,
                     std::ostream& out) const = 0;

  int Execute(Client& client, const ClientOptions& options, const options::Flags& flags,
              std::ostream& out, std::ostream& err) const final {
    Result<Reply> result = Query(client, flags);
    // The client may hand back an answered error either as its result or inside the reply.
    const Status status = result.ok() ? result->status : result.status();
    if (int code = ReportFailure(status, TreatsAsSuccess(status.code()), options, err); code != 0) {
      return code;
    }
    Reply reply;
    if (result.ok()) {
      reply = std::move(*result);
    } else {
      reply.status = status;
    }
    if (Status written = WriteFiles(reply, flags); !written.ok()) {
      return ReportFailure(written, false, options, err);
    }
    Print(reply, flags, flags.GetBool("json"), out);
    return 0;
  }
};

using MapQueryCommand = QueryCommand<core::MapQueryReply>;

std::unique_ptr<CommandInterface> CreateStatusCommand();
std::unique_ptr<CommandInterface> CreateMapsCommand();
std::unique_ptr<CommandInterface> CreateMapCreateCommand();
std::unique_ptr<CommandInterface> CreateKeyframesCommand();
std::unique_ptr<CommandInterface> CreatePlacesCommand();
std::unique_ptr<CommandInterface> CreatePlaceCommand();
std::unique_ptr<CommandInterface> CreateRenderCommand();
std::unique_ptr<CommandInterface> CreateConfigCommand();
std::unique_ptr<CommandInterface> CreateJunctionsCommand();
std::unique_ptr<CommandInterface> CreateExportCommand();
std::unique_ptr<CommandInterface> CreateImportCommand();
std::unique_ptr<CommandInterface> CreateRouteCommand();
std::unique_ptr<CommandInterface> CreateLocalizeCommand();
std::unique_ptr<CommandInterface> CreateImportGridCommand();
// edge block, edge open, edge list, edge restrict, edge unrestrict.
std::vector<std::unique_ptr<CommandInterface>> CreateEdgeCommands();

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_COMMAND_INTERFACE_H_
