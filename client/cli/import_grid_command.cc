// `placegraph import-grid --map M FILE`: a building's occupancy grid (a ROS map_server YAML with its
// PGM/PNG, or a floor-plan PNG with --resolution) turned into the map's prior junction layer: the
// forks the grid fork detector finds (END, T, L, CROSS) and the corridors between them, sent to
// placegraphd, which stores them as the map's prior (creating the map when missing). `placegraph
// junctions` then lists them as "prior" until robots confirm or contradict them.
//
// --json prints one object:
//   {"map_id": "demo", "source": "building.yaml", "junctions": 12, "corridors": 14,
//    "types": {"END": 4, "T": 5, "L": 2, "CROSS": 1}}
#include <array>
#include <cstdlib>
#include <optional>
#include <string>

#include "client/cli/command_interface.h"
#include "client/cli/image_commands.h"
#include "client/cli/grid_prior.h"
#include "client/cli/json_writer.h"
#include "service/core/junction_graph.h"

namespace placegraph::cli {
namespace {

constexpr std::array<core::JunctionType, 4> kTypes = {core::JunctionType::kEnd, core::JunctionType::kT,
                                                      core::JunctionType::kL, core::JunctionType::kCross};

// The request the grid makes: its forks and the corridors between them.
core::ImportPriorRequest PriorRequest(const std::string& map_id, const std::string& source,
                                      const mapping::grid_forks::ForkMap& forks) {
  core::ImportPriorRequest request;
  request.map_id = map_id;
  request.source = source;
  for (const auto& f : forks.forks) request.junctions.push_back({f.type, f.position.x(), f.position.y()});
  for (const auto& c : forks.corridors) {
    request.corridors.push_back({static_cast<uint32_t>(c.from), static_cast<uint32_t>(c.to), c.length_m, c.width_m});
  }
  return request;
}

class ImportGridCommand : public QueryCommand<core::ImportPriorReply> {
 public:
  std::string name() const override { return ImportGridCommandText().name; }
  std::string synopsis() const override { return ImportGridCommandText().synopsis; }
  std::string summary() const override { return ImportGridCommandText().summary; }
  std::vector<std::string> positional_names() const override { return {"FILE"}; }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "map id (required; created when missing)");
    flags->DefineString("resolution", "", "R", "metres per pixel of a floor-plan image (default 0.05; not for YAML)");
  }
  Status CheckArguments(const options::Flags& flags) const override {
    if (flags.GetString("map").empty()) return InvalidArgument("import-grid needs --map");
    if (auto r = Resolution(flags); !r.ok()) return r.status();
    return Status::Ok();
  }
  Result<core::ImportPriorReply> Query(Client& client, const options::Flags& flags) const override {
    const std::string file = flags.positional()[0];
    auto grid = LoadBuildingGrid(file, *Resolution(flags));
    if (!grid.ok()) return grid.status();
    auto forks = DetectGridForks(*grid, mapping::grid_forks::GridForkOptions{});
    if (!forks.ok()) return forks.status();
    request_ = PriorRequest(flags.GetString("map"), std::filesystem::path(file).filename().string(), *forks);
    return client.ImportPrior(request_);
  }

  void Print(const core::ImportPriorReply& reply, const options::Flags& flags, bool json,
             std::ostream& out) const override {
    std::array<size_t, 5> by_type{};
    for (const core::PriorJunction& j : request_.junctions) ++by_type[static_cast<size_t>(j.type)];
    if (json) {
      JsonWriter w;
      w.BeginObject()
          .Field("map_id", request_.map_id)
          .Field("source", request_.source)
          .Field("junctions", reply.junctions)
          .Field("corridors", reply.corridors)
          .Key("types")
          .BeginObject();
      for (const core::JunctionType t : kTypes) {
        w.Field(core::JunctionTypeName(t), static_cast<uint64_t>(by_type[static_cast<size_t>(t)]));
      }
      w.EndObject().EndObject();
      out << w.str() << "\n";
      return;
    }
    out << "map " << request_.map_id << ": prior junction layer from " << request_.source << ": " << reply.junctions
        << " junctions (";
    for (size_t i = 0; i < kTypes.size(); ++i) {
      out << (i ? ", " : "") << by_type[static_cast<size_t>(kTypes[i])] << " " << core::JunctionTypeName(kTypes[i]);
    }
    out << "), " << reply.corridors << " corridors\n";
  }

 private:
  static Result<std::optional<double>> Resolution(const options::Flags& flags) {
    const std::string& text = flags.GetString("resolution");
    if (text.empty()) return std::optional<double>();
    char* end = nullptr;
    const double r = std::strtod(text.c_str(), &end);
    if (*end != '\0' || !(r > 0.0)) return InvalidArgument("--resolution must be metres per pixel > 0, got '" + text + "'");
    return std::optional<double>(r);
  }

  mutable core::ImportPriorRequest request_;  // what Query sent, for Print
};

}  // namespace

std::unique_ptr<CommandInterface> CreateImportGridCommand() { return std::make_unique<ImportGridCommand>(); }

}  // namespace placegraph::cli
