// `placegraph route --map M --from X --to Y [--avoid LIST] [--robot R] [--cost length|time|localizable]`:
// the cheapest route and its turn-by-turn directions.
//
// --json prints one object:
//   {"map_id": "lab", "length_m": 18.4, "cost": 18.4, "cost_unit": "m", "nodes": ["place:2",
//    "junction:5", "place:3"], "steps": [{"node": "place:2", "x": 0, "y": 0, "length_m": 0,
//    "edge_id": 0, "instruction": "start at the corridor (place 2)"}, ...]}
#include "client/cli/route_command.h"

#include <charconv>
#include <cmath>
#include <string>

#include "client/cli/cell_format.h"
#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "client/cli/table_printer.h"
#include "service/core/coco_classes.h"

namespace placegraph::cli {
namespace {

using Align = TablePrinter::Align;

std::optional<uint64_t> ParseId(std::string_view text) {
  uint64_t value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::optional<double> ParseNumber(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// "place:12", "junction:5" or "12".
std::optional<core::RouteNodeRef> ParseNode(const std::string& text) {
  auto colon = text.find(':');
  if (colon == std::string::npos) {
    if (auto id = ParseId(text)) return core::RouteNodeRef{core::NodeKind::kPlace, *id};
    return std::nullopt;
  }
  const std::string kind = text.substr(0, colon);
  auto id = ParseId(std::string_view(text).substr(colon + 1));
  if (!id) return std::nullopt;
  if (kind == "place") return core::RouteNodeRef{core::NodeKind::kPlace, *id};
  if (kind == "junction") return core::RouteNodeRef{core::NodeKind::kJunction, *id};
  return std::nullopt;
}

std::string NodeText(core::NodeKind kind, uint64_t id) {
  return (kind == core::NodeKind::kJunction ? "junction:" : "place:") + std::to_string(id);
}

class RouteCommand : public QueryCommand<core::RouteReply> {
 public:
  std::string name() const override { return "route"; }
  std::string synopsis() const override {
    return "route --map M --from X --to Y [--avoid LIST] [--robot R] [--cost length|time|localizable]";
  }
  std::string summary() const override { return "the cheapest route between two places and how to walk it"; }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "map id (required)");
    flags->DefineString("from", "", "X", "start: place:ID, junction:ID, ID (a place) or x,y (a pose)");
    flags->DefineString("to", "", "Y", "goal: as --from, or category:NAME, class:NAME (nearest place that saw it)");
    flags->DefineString("avoid", "", "LIST", "comma-separated nodes and edge:ID never to use");
    flags->DefineString("robot", "", "R", "the robot: its edge restrictions apply");
    flags->DefineChoice("cost", "length", {"length", "time", "localizable"}, "what the route minimises");
    flags->DefineBool("use-blocked", "also use edges marked blocked");
  }
  Status CheckArguments(const options::Flags& flags) const override {
    if (flags.GetString("map").empty()) return InvalidArgument("route needs --map");
    if (flags.GetString("from").empty() || flags.GetString("to").empty()) return InvalidArgument("route needs --from and --to");
    core::RouteRequest request;
    return Build(flags, request);
  }
  Result<core::RouteReply> Query(Client& client, const options::Flags& flags) const override {
    core::RouteRequest request;
    if (Status s = Build(flags, request); !s.ok()) return s;
    return client.Route(request);
  }

  void Print(const core::RouteReply& reply, const options::Flags& flags, bool json, std::ostream& out) const override {
    const bool time = flags.GetString("cost") == "time";
    if (json) {
      JsonWriter w;
      w.BeginObject()
          .Field("map_id", flags.GetString("map"))
          .Field("length_m", reply.length_m)
          .Field("cost", reply.cost)
          .Field("cost_unit", std::string(time ? "s" : "m"))
          .Key("nodes")
          .BeginArray();
      for (const core::RouteStep& s : reply.steps) w.String(NodeText(s.kind, s.node_id));
      w.EndArray().Key("steps").BeginArray();
      for (const core::RouteStep& s : reply.steps) {
        w.BeginObject()
            .Field("node", NodeText(s.kind, s.node_id))
            .Field("x", s.x)
            .Field("y", s.y)
            .Field("length_m", s.length_m)
            .Field("edge_id", s.edge_id)
            .Field("instruction", s.instruction)
            .EndObject();
      }
      w.EndArray().EndObject();
      out << w.str() << "\n";
      return;
    }
    TablePrinter table({{"STEP", Align::kRight}, {"NODE"}, {"POSITION"}, {"EDGE (m)", Align::kRight}, {"DIRECTIONS"}});
    for (size_t i = 0; i < reply.steps.size(); ++i) {
      const core::RouteStep& s = reply.steps[i];
      table.AddRow({std::to_string(i + 1), NodeText(s.kind, s.node_id),
                    "(" + FormatFixed(s.x, 1) + ", " + FormatFixed(s.y, 1) + ")", i ? FormatFixed(s.length_m, 1) : "-",
                    s.instruction});
    }
    table.Print(out);
    out << "total " << FormatFixed(reply.length_m, 1) << " m";
    if (time) out << ", about " << FormatFixed(reply.cost, 0) << " s";
    out << "\n";
  }

 private:
  static Status Build(const options::Flags& flags, core::RouteRequest& request) {
    request.map_id = flags.GetString("map");
    request.robot_id = flags.GetString("robot");
    request.avoid_blocked = !flags.GetBool("use-blocked");
    const std::string& cost = flags.GetString("cost");
    request.cost = cost == "time" ? core::RouteCost::kTime
                   : cost == "localizable" ? core::RouteCost::kLocalizable
                                           : core::RouteCost::kLength;
    if (Status s = ParseRouteEnd(flags.GetString("from"), true, request); !s.ok()) return s;
    if (Status s = ParseRouteEnd(flags.GetString("to"), false, request); !s.ok()) return s;
    return ParseRouteAvoid(flags.GetString("avoid"), request);
  }
};

}  // namespace

Status ParseRouteEnd(const std::string& text, bool from, core::RouteRequest& request) {
  const char* flag = from ? "--from" : "--to";
  auto bad = [&](const std::string& why) { return InvalidArgument(std::string(flag) + " '" + text + "': " + why); };
  if (auto node = ParseNode(text)) {
    (from ? request.from_kind : request.to_kind) = node->kind;
    (from ? request.from_id : request.to_id) = node->id;
    (from ? request.from_by : request.to_by) = core::RouteEndKind::kNode;
    return Status::Ok();
  }
  if (auto comma = text.find(','); comma != std::string::npos) {
    auto x = ParseNumber(text.substr(0, comma));
    auto y = ParseNumber(text.substr(comma + 1));
    if (!x || !y) return bad("a pose is x,y in metres");
    (from ? request.from_x : request.to_x) = *x;
    (from ? request.from_y : request.to_y) = *y;
    (from ? request.from_by : request.to_by) = core::RouteEndKind::kPose;
    return Status::Ok();
  }
  const bool category = text.starts_with("category:"), object = text.starts_with("class:");
  if ((category || object) && from) return bad("a route starts at a node or a pose");
  if (category) {
    request.to_category = text.substr(9);
    if (request.to_category.empty()) return bad("no category named");
    request.to_by = core::RouteEndKind::kCategory;
    return Status::Ok();
  }
  if (object) {
    const std::string name = text.substr(6);
    std::optional<uint16_t> id = core::CocoClassId(name);
    if (!id) {
      if (auto number = ParseId(name); number && *number < core::kNumCocoClasses) id = static_cast<uint16_t>(*number);
    }
    if (!id) return bad("not a COCO class name or id");
    request.to_class = *id;
    request.to_by = core::RouteEndKind::kObjectClass;
    return Status::Ok();
  }
  return bad("expected place:ID, junction:ID, ID, x,y" + std::string(from ? "" : ", category:NAME or class:NAME"));
}

Status ParseRouteAvoid(const std::string& text, core::RouteRequest& request) {
  size_t start = 0;
  while (start < text.size()) {
    size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    const std::string item = text.substr(start, comma - start);
    start = comma + 1;
    if (item.starts_with("edge:")) {
      auto id = ParseId(std::string_view(item).substr(5));
      if (!id) return InvalidArgument("--avoid '" + item + "': an edge is edge:ID");
      request.avoid_edges.push_back(*id);
    } else if (auto node = ParseNode(item)) {
      request.avoid_nodes.push_back(*node);
    } else {
      return InvalidArgument("--avoid '" + item + "': expected place:ID, junction:ID, ID or edge:ID");
    }
  }
  return Status::Ok();
}

std::unique_ptr<CommandInterface> CreateRouteCommand() { return std::make_unique<RouteCommand>(); }

}  // namespace placegraph::cli
