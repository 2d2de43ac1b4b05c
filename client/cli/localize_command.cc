// `placegraph localize --map M --observation FILE.json [--top K]`: which paths of the map's junction
// layer the robot just travelled, ranked by W (README "Localize").
//
// --json prints one object:
//   {"map_id": "lab", "hypotheses": [{"rank": 1, "weight": 0.72, "junctions": [4, 5],
//    "edge_id": 281474976710661, "along_m": 12.4, "x": 3.5, "y": -2}, ...]}
#include <cstdint>
#include <string>

#include "client/cli/cell_format.h"
#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "client/cli/observation_file.h"
#include "client/cli/table_printer.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::cli {
namespace {

using Align = TablePrinter::Align;

std::string PathText(const std::vector<uint64_t>& ids) {
  std::string text;
  for (size_t i = 0; i < ids.size(); ++i) text += (i ? " > " : "") + std::to_string(ids[i]);
  return text;
}

class LocalizeCommand : public QueryCommand<core::LocalizeReply> {
 public:
  std::string name() const override { return "localize"; }
  std::string synopsis() const override { return "localize --map M --observation FILE.json [--top K]"; }
  std::string summary() const override { return "which path of the junction layer the robot just travelled, best first"; }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "map id (required)");
    flags->DefineString("observation", "", "FILE", "the travelled path as JSON (README \"Localize\"; required)");
    flags->DefineInt("top", 0, 0, static_cast<int64_t>(transport::idl::kMaxHypotheses), "K",
                     "candidate paths to list (0: the daemon's default)");
  }
  Status CheckArguments(const options::Flags& flags) const override {
    if (flags.GetString("map").empty()) return InvalidArgument("localize needs --map");
    if (flags.GetString("observation").empty()) return InvalidArgument("localize needs --observation FILE.json");
    return Build(flags).status();
  }
  Result<core::LocalizeReply> Query(Client& client, const options::Flags& flags) const override {
    Result<core::LocalizeRequest> request = Build(flags);
    if (!request.ok()) return request.status();
    return client.Localize(*request);
  }

  void Print(const core::LocalizeReply& reply, const options::Flags& flags, bool json, std::ostream& out) const override {
    if (json) {
      JsonWriter w;
      w.BeginObject().Field("map_id", flags.GetString("map")).Key("hypotheses").BeginArray();
      for (size_t i = 0; i < reply.hypotheses.size(); ++i) {
        const core::PathHypothesis& h = reply.hypotheses[i];
        w.BeginObject().Field("rank", static_cast<uint64_t>(i + 1)).Field("weight", h.weight).Key("junctions").BeginArray();
        for (uint64_t id : h.junction_ids) w.Uint(id);
        w.EndArray().Field("edge_id", h.edge_id).Field("along_m", h.along_m).Field("x", h.x).Field("y", h.y).EndObject();
      }
      w.EndArray().EndObject();
      out << w.str() << "\n";
      return;
    }
    if (reply.hypotheses.empty()) {
      out << "no path of map " << flags.GetString("map") << " fits the observation\n";
      return;
    }
    TablePrinter table({{"RANK", Align::kRight}, {"W", Align::kRight}, {"JUNCTIONS"}, {"EDGE", Align::kRight},
                        {"ALONG (m)", Align::kRight}, {"POSITION"}});
    for (size_t i = 0; i < reply.hypotheses.size(); ++i) {
      const core::PathHypothesis& h = reply.hypotheses[i];
      table.AddRow({std::to_string(i + 1), FormatFixed(h.weight, 3), PathText(h.junction_ids), std::to_string(h.edge_id),
                    FormatFixed(h.along_m, 1), "(" + FormatFixed(h.x, 1) + ", " + FormatFixed(h.y, 1) + ")"});
    }
    table.Print(out);
  }

 private:
  static Result<core::LocalizeRequest> Build(const options::Flags& flags) {
    Result<core::LocalizeRequest> request = ReadObservationFile(flags.GetString("observation"));
    if (!request.ok()) return request.status();
    request->map_id = flags.GetString("map");
    request->max_hypotheses = static_cast<uint32_t>(flags.GetInt("top"));
    // Caught here with the file named, rather than as the transport's refusal to send it.
    if (Status s = transport::CheckWireBounds(*request); !s.ok()) {
      return InvalidArgument(flags.GetString("observation") + ": " + s.message());
    }
    return request;
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreateLocalizeCommand() { return std::make_unique<LocalizeCommand>(); }

}  // namespace placegraph::cli
