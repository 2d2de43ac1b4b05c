// The `placegraph` command-line tool: hands argv to the command runner and exits with its code.
// The image commands only stand in here: placegraph-images runs them (image_commands.h).
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "client/cli/command_interface.h"
#include "client/cli/command_runner.h"
#include "client/cli/image_commands.h"

int main(int argc, char** argv) {
  std::vector<std::unique_ptr<placegraph::cli::CommandInterface>> commands;
  commands.push_back(placegraph::cli::CreateStatusCommand());
  commands.push_back(placegraph::cli::CreateMapsCommand());
  commands.push_back(placegraph::cli::CreateMapCreateCommand());
  commands.push_back(placegraph::cli::CreateKeyframesCommand());
  commands.push_back(placegraph::cli::CreatePlacesCommand());
  commands.push_back(placegraph::cli::CreatePlaceCommand());
  commands.push_back(placegraph::cli::CreateStandIn(placegraph::cli::RenderCommandText()));
  commands.push_back(placegraph::cli::CreateConfigCommand());
  commands.push_back(placegraph::cli::CreateJunctionsCommand());
  commands.push_back(placegraph::cli::CreateStandIn(placegraph::cli::ExportCommandText()));
  commands.push_back(placegraph::cli::CreateImportCommand());
  commands.push_back(placegraph::cli::CreateRouteCommand());
  commands.push_back(placegraph::cli::CreateLocalizeCommand());
  commands.push_back(placegraph::cli::CreateStandIn(placegraph::cli::ImportGridCommandText()));
  for (auto& c : placegraph::cli::CreateEdgeCommands()) commands.push_back(std::move(c));
  const std::vector<std::string> args(argv + 1, argv + argc);
  const int code = placegraph::cli::RunCommandLine(commands, args, std::cout, std::cerr);
  // The DDS participant is gone already; skipping the static destructors saves Fast DDS's own
  // teardown at exit (measured 110-125 ms of a 240 ms `placegraph status`).
  std::cout.flush();
  std::cerr.flush();
  std::_Exit(code);
}
