// `placegraph edge block|open|restrict|unrestrict ID --map M ...` and `placegraph edge list --map M`:
// mark a map's edge blocked or open (routes avoid blocked edges until reopened, by this command or
// by a robot driving the edge), restrict it for one robot, list what is said of the map's edges.
//
// --json prints one object: {"map_id": "lab", "edges": [{"edge_id": 3, "from": "place:1",
//   "to": "place:2", "length_m": 9.5, "traversals": 4, "blocked": true, "reason": "pallet",
//   "changed_by": "cli", "changed_ns": ..., "timed_traversals": 2, "mean_s": 12.5, "p50_s": 12,
//   "p90_s": 14}], "restrictions": [{"edge_id": 3, "robot_id": "tall-bot", "reason": "low door"}]}
#include <charconv>
#include <cstdio>
#include <string>

#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "client/cli/table_printer.h"

namespace placegraph::cli {
namespace {

std::string NodeText(core::NodeKind kind, uint64_t id) {
  return (kind == core::NodeKind::kJunction ? "junction:" : "place:") + std::to_string(id);
}

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", s);
  return text;
}

struct EdgeVerb {
  core::EdgeCommand command;
  const char* word;
  const char* summary;
  bool needs_robot;
  bool takes_reason;
};

class EdgeCommand : public QueryCommand<core::EdgeReply> {
 public:
  explicit EdgeCommand(EdgeVerb verb) : verb_(verb) {}

  std::string name() const override { return std::string("edge ") + verb_.word; }
  std::string synopsis() const override {
    if (verb_.command == core::EdgeCommand::kList) return "edge list --map M [--json]";
    std::string s = name() + " ID --map M";
    if (verb_.needs_robot) s += " --robot R";
    if (verb_.takes_reason) s += " [--reason TEXT]";
    return s;
  }
  std::string summary() const override { return verb_.summary; }
  std::vector<std::string> positional_names() const override {
    if (verb_.command == core::EdgeCommand::kList) return {};
    return {"ID"};
  }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "map id (required)");
    if (verb_.needs_robot) flags->DefineString("robot", "", "R", "the robot the restriction is for (required)");
    if (verb_.takes_reason) flags->DefineString("reason", "", "TEXT", "why, shown to people and in map events");
  }
  Status CheckArguments(const options::Flags& flags) const override {
    if (flags.GetString("map").empty()) return InvalidArgument(name() + " needs --map");
    if (verb_.needs_robot && flags.GetString("robot").empty()) return InvalidArgument(name() + " needs --robot");
    if (verb_.command != core::EdgeCommand::kList && !EdgeId(flags)) {
      return InvalidArgument("edge ID must be a number, got '" + flags.positional()[0] + "'");
    }
    return Status::Ok();
  }
  Result<core::EdgeReply> Query(Client& client, const options::Flags& flags) const override {
    core::EdgeRequest request;
    request.map_id = flags.GetString("map");
    request.command = verb_.command;
    if (verb_.command != core::EdgeCommand::kList) request.edge_id = *EdgeId(flags);
    if (verb_.needs_robot) request.robot_id = flags.GetString("robot");
    if (verb_.takes_reason) request.reason = flags.GetString("reason");
    return client.Edge(request);
  }

  void Print(const core::EdgeReply& reply, const options::Flags& flags, bool json, std::ostream& out) const override {
    const std::string map_id = flags.GetString("map");
    if (json) {
      JsonWriter w;
      w.BeginObject().Field("map_id", map_id).Key("edges").BeginArray();
      for (const core::EdgeListing& e : reply.edges) {
        w.BeginObject()
            .Field("edge_id", e.edge_id)
            .Field("from", NodeText(e.from_kind, e.from_id))
            .Field("to", NodeText(e.to_kind, e.to_id))
            .Field("length_m", e.length_m)
            .Field("traversals", e.traversals)
            .Field("blocked", e.blocked)
            .Field("reason", e.reason)
            .Field("changed_by", e.changed_by)
            .Field("changed_ns", e.changed_ns)
            .Field("timed_traversals", e.timed_traversals)
            .Field("mean_s", e.mean_s)
            .Field("p50_s", e.p50_s)
            .Field("p90_s", e.p90_s)
            .EndObject();
      }
      w.EndArray().Key("restrictions").BeginArray();
      for (const core::EdgeRestrictionInfo& r : reply.restrictions) {
        w.BeginObject().Field("edge_id", r.edge_id).Field("robot_id", r.robot_id).Field("reason", r.reason).EndObject();
      }
      w.EndArray().EndObject();
      out << w.str() << "\n";
      return;
    }
    if (verb_.command != core::EdgeCommand::kList) {
      const uint64_t id = *EdgeId(flags);
      switch (verb_.command) {
        case core::EdgeCommand::kBlock: out << "map " << map_id << ": edge " << id << " blocked\n"; break;
        case core::EdgeCommand::kOpen: out << "map " << map_id << ": edge " << id << " open\n"; break;
        case core::EdgeCommand::kRestrict:
          out << "map " << map_id << ": edge " << id << " restricted for " << flags.GetString("robot") << "\n";
          break;
        default: out << "map " << map_id << ": edge " << id << " unrestricted for " << flags.GetString("robot") << "\n";
      }
      return;
    }
    using Col = TablePrinter::Column;
    constexpr auto kRight = TablePrinter::Align::kRight;
    TablePrinter edges({Col{"EDGE", kRight}, Col{"FROM"}, Col{"TO"}, Col{"LENGTH_M", kRight}, Col{"TRAVERSALS", kRight},
                        Col{"STATE"}, Col{"REASON"}, Col{"BY"}, Col{"TIMED", kRight}, Col{"MEAN_S", kRight},
                        Col{"P50_S", kRight}, Col{"P90_S", kRight}});
    for (const core::EdgeListing& e : reply.edges) {
      const bool timed = e.timed_traversals > 0;
      edges.AddRow({std::to_string(e.edge_id), NodeText(e.from_kind, e.from_id), NodeText(e.to_kind, e.to_id),
                    Seconds(e.length_m), std::to_string(e.traversals), e.blocked ? "blocked" : "open", e.reason,
                    e.changed_by, std::to_string(e.timed_traversals), timed ? Seconds(e.mean_s) : "-",
                    timed ? Seconds(e.p50_s) : "-", timed ? Seconds(e.p90_s) : "-"});
    }
    out << "map " << map_id << ": " << reply.edges.size() << " edges with a state, a restriction or learned times\n";
    if (edges.rows() > 0) edges.Print(out);
    if (!reply.restrictions.empty()) {
      TablePrinter restrictions({Col{"EDGE", kRight}, Col{"ROBOT"}, Col{"REASON"}});
      for (const core::EdgeRestrictionInfo& r : reply.restrictions) {
        restrictions.AddRow({std::to_string(r.edge_id), r.robot_id, r.reason});
      }
      out << "restrictions:\n";
      restrictions.Print(out);
    }
  }

 private:
  static std::optional<uint64_t> EdgeId(const options::Flags& flags) {
    const std::string& text = flags.positional()[0];
    uint64_t id = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
    return id;
  }

  const EdgeVerb verb_;
};

}  // namespace

std::vector<std::unique_ptr<CommandInterface>> CreateEdgeCommands() {
  const EdgeVerb verbs[] = {
      {core::EdgeCommand::kBlock, "block", "mark an edge blocked: routes avoid it until it is opened or driven", false,
       true},
      {core::EdgeCommand::kOpen, "open", "mark a blocked edge open again", false, false},
      {core::EdgeCommand::kList, "list", "a map's blocked, restricted and timed edges", false, false},
      {core::EdgeCommand::kRestrict, "restrict", "forbid one robot an edge (too narrow, stairs, a door)", true, true},
      {core::EdgeCommand::kUnrestrict, "unrestrict", "lift a robot's restriction on an edge", true, false},
  };
  std::vector<std::unique_ptr<CommandInterface>> out;
  for (const EdgeVerb& v : verbs) out.push_back(std::make_unique<EdgeCommand>(v));
  return out;
}

}  // namespace placegraph::cli
