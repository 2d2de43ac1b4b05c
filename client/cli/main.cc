// The `placegraph` command-line tool: hands argv to the command runner and exits with its code.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "client/cli/command_interface.h"
#include "client/cli/command_runner.h"

int main(int argc, char** argv) {
  std::vector<std::unique_ptr<placegraph::cli::CommandInterface>> commands;
  commands.push_back(placegraph::cli::CreateStatusCommand());
  commands.push_back(placegraph::cli::CreateMapsCommand());
  commands.push_back(placegraph::cli::CreateMapCreateCommand());
  commands.push_back(placegraph::cli::CreateKeyframesCommand());
  commands.push_back(placegraph::cli::CreatePlacesCommand());
  commands.push_back(placegraph::cli::CreatePlaceCommand());
  commands.push_back(placegraph::cli::CreateRenderCommand());
  commands.push_back(placegraph::cli::CreateConfigCommand());
  commands.push_back(placegraph::cli::CreateJunctionsCommand());
  commands.push_back(placegraph::cli::CreateExportCommand());
  commands.push_back(placegraph::cli::CreateImportCommand());
  commands.push_back(placegraph::cli::CreateRouteCommand());
  commands.push_back(placegraph::cli::CreateLocalizeCommand());
  commands.push_back(placegraph::cli::CreateImportGridCommand());
  const std::vector<std::string> args(argv + 1, argv + argc);
  return placegraph::cli::RunCommandLine(commands, args, std::cout, std::cerr);
}
