#include "client/cli/image_commands.h"

namespace placegraph::cli {
namespace {

class StandIn final : public CommandInterface {
 public:
  explicit StandIn(CommandText text) : text_(std::move(text)) {}
  std::string name() const override { return text_.name; }
  std::string synopsis() const override { return text_.synopsis; }
  std::string summary() const override { return text_.summary; }
  std::string program() const override { return kImageCommandsProgram; }
  // Never reached: the runner execs program() before parsing flags.
  int Execute(Client&, const ClientOptions&, const options::Flags&, std::ostream&,
              std::ostream& err) const override {
    err << "placegraph: " << text_.name << " runs in " << kImageCommandsProgram << "\n";
    return 2;
  }

 private:
  const CommandText text_;
};

}  // namespace

CommandText RenderCommandText() {
  return {"render", "render --map M --png OUT [--floorplan PLAN.png]",
          "draw the live map into a PNG, over its floor plan if given"};
}

CommandText ExportCommandText() {
  return {"export", "export --map M --format geojson|dot|png|snapshot --out FILE [--floorplan PLAN.png]",
          "write the whole map to a file: a Nav2 route graph, a Graphviz graph, a PNG or a snapshot"};
}

CommandText ImportGridCommandText() {
  return {"import-grid", "import-grid --map M FILE.yaml|FILE.png [--resolution R]",
          "a building's occupancy grid as the map's prior junction layer (forks and corridors)"};
}

std::unique_ptr<CommandInterface> CreateStandIn(CommandText text) {
  return std::make_unique<StandIn>(std::move(text));
}

}  // namespace placegraph::cli
