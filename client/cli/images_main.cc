// placegraph-images: the `placegraph` commands that read or write images (image_commands.h), which
// `placegraph` execs with its own arguments; the same runner, flags and exit codes.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "client/cli/command_interface.h"
#include "client/cli/command_runner.h"

int main(int argc, char** argv) {
  std::vector<std::unique_ptr<placegraph::cli::CommandInterface>> commands;
  commands.push_back(placegraph::cli::CreateRenderCommand());
  commands.push_back(placegraph::cli::CreateExportCommand());
  commands.push_back(placegraph::cli::CreateImportGridCommand());
  const std::vector<std::string> args(argv + 1, argv + argc);
  return placegraph::cli::RunCommandLine(commands, args, std::cout, std::cerr);
}
