// The commands that read or write images through OpenCV's codecs (render, export, import-grid).
// They run in placegraph-images, which `placegraph` execs for them, so that every other command
// starts without the ~110 libraries imgcodecs loads (measured: 110 of 147 ms of a start's CPU).
#ifndef PLACEGRAPH_CLIENT_CLI_IMAGE_COMMANDS_H_
#define PLACEGRAPH_CLIENT_CLI_IMAGE_COMMANDS_H_

#include <memory>
#include <string>
#include <vector>

#include "client/cli/command_interface.h"

namespace placegraph::cli {

// What `placegraph --help` says of a command, shared by the command and its stand-in.
struct CommandText {
  std::string name;
  std::string synopsis;
  std::string summary;
};

CommandText RenderCommandText();
CommandText ExportCommandText();
CommandText ImportGridCommandText();

// The program beside `placegraph` that runs the image commands.
inline constexpr char kImageCommandsProgram[] = "placegraph-images";

// The stand-in in `placegraph` for an image command: its help line, and program() naming
// kImageCommandsProgram, which the runner execs with the same arguments.
std::unique_ptr<CommandInterface> CreateStandIn(CommandText text);

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_IMAGE_COMMANDS_H_
