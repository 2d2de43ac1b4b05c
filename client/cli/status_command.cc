// `placegraph status [--map M]`: what placegraphd has ingested, per robot, and what it rejected.
//
// --json prints one object (numbers as JSON numbers, ids as strings):
//   {"uptime_s": 312.5, "keyframes_total": 1200, "rejects_total": 3,
//    "robot_count": 2, "reject_pair_count": 1, "service_time_ns": 1714564800123456789,
//    "resident_bytes": 91357184, "pending_samples": 0, "pending_bytes": 0, "mapping_queue": 0,
//    "map_id": "lab",                                   <- only with --map
//    "robots": [{"map_id": "lab", "robot_id": "r1", "keyframes_stored": 600,
//                "last_keyframe_id": 600, "ingest_rate_hz": 2.5, "rejects": 1,
//                "last_seen_ns": 1475353881795}],
//    "reject_counts": [{"robot_id": "r1", "reason": "non_finite_pose", "count": 1}],
//    "undecodable_total": 2,
//    "undecodable": [{"writer": "0110c3a3...0102", "kind": "keyframe", "map_id": "lab",
//                     "robot_id": "r1", "count": 2}]}
// "undecodable" lists per DDS writer the samples the daemon could not decode, with the robot the
// writer announced in an earlier sample ("" when none); with --map, those of the map's robots.
// "reason" is core::RejectReasonName(). uptime_s, keyframes_total, rejects_total, robot_count and
// reject_pair_count are the whole service's even with --map; robots are those of the map,
// reject_counts those of its robots. The daemon lists its 1,024 most recently seen robots and its
// 4,096 largest reject counts; robot_count and reject_pair_count count them all.
// last_seen_ns is on the service's own steady clock (IDL), so the table does not show it as a date.

#include <algorithm>
#include <set>

#include "client/cli/cell_format.h"
#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "client/cli/table_printer.h"

namespace placegraph::cli {
namespace {

using Align = TablePrinter::Align;

// The status query covers every map; --map narrows what is shown to the map's robots.
core::MapQueryReply OnlyMap(core::MapQueryReply reply, const std::string& map_id) {
  auto& robots = reply.robots;
  robots.erase(std::remove_if(robots.begin(), robots.end(),
                              [&](const core::RobotStatus& r) { return r.map_id != map_id; }),
               robots.end());
  std::set<std::string> robot_ids;
  for (const core::RobotStatus& robot : robots) robot_ids.insert(robot.robot_id);
  auto& counts = reply.reject_counts;
  counts.erase(
      std::remove_if(counts.begin(), counts.end(),
                     [&](const core::RejectCount& c) { return robot_ids.count(c.robot_id) == 0; }),
      counts.end());
  auto& undecodable = reply.undecodable;
  undecodable.erase(std::remove_if(undecodable.begin(), undecodable.end(),
                                   [&](const core::UndecodableCount& u) { return u.map_id != map_id; }),
                    undecodable.end());
  return reply;
}

void WriteJson(const core::MapQueryReply& reply, const std::string& map_id, std::ostream& out) {
  JsonWriter json;
  json.BeginObject()
      .Field("uptime_s", reply.uptime_s)
      .Field("keyframes_total", reply.keyframes_total)
      .Field("rejects_total", reply.rejects_total)
      .Field("robot_count", static_cast<uint64_t>(reply.robot_count))
      .Field("reject_pair_count", static_cast<uint64_t>(reply.reject_pair_count))
      .Field("service_time_ns", reply.service_time_ns)
      .Field("resident_bytes", reply.resident_bytes)
      .Field("pending_samples", reply.pending_samples)
      .Field("pending_bytes", reply.pending_bytes)
      .Field("mapping_queue", reply.mapping_queue);
  if (!map_id.empty()) json.Field("map_id", map_id);
  json.Key("robots").BeginArray();
  for (const core::RobotStatus& robot : reply.robots) {
    json.BeginObject()
        .Field("map_id", robot.map_id)
        .Field("robot_id", robot.robot_id)
        .Field("keyframes_stored", robot.keyframes_stored)
        .Field("last_keyframe_id", robot.last_keyframe_id)
        .Field("ingest_rate_hz", robot.ingest_rate_hz)
        .Field("rejects", robot.rejects)
        .Field("last_seen_ns", robot.last_seen_ns)
        .EndObject();
  }
  json.EndArray().Key("reject_counts").BeginArray();
  for (const core::RejectCount& count : reply.reject_counts) {
    json.BeginObject()
        .Field("robot_id", count.robot_id)
        .Field("reason", core::RejectReasonName(count.reason))
        .Field("count", count.count)
        .EndObject();
  }
  json.EndArray().Field("undecodable_total", reply.undecodable_total).Key("undecodable").BeginArray();
  for (const core::UndecodableCount& u : reply.undecodable) {
    json.BeginObject()
        .Field("writer", u.writer)
        .Field("kind", core::SampleKindName(u.kind))
        .Field("map_id", u.map_id)
        .Field("robot_id", u.robot_id)
        .Field("count", u.count)
        .EndObject();
  }
  json.EndArray().EndObject();
  out << json.str() << "\n";
}

void PrintTables(const core::MapQueryReply& reply, std::ostream& out) {
  out << "uptime " << FormatDuration(reply.uptime_s) << ", keyframes accepted "
      << reply.keyframes_total << ", rejects " << reply.rejects_total << "\n";
  out << "memory " << FormatFixed(static_cast<double>(reply.resident_bytes) / (1 << 20), 1)
      << " MiB resident, " << reply.pending_samples << " samples waiting for keyframes ("
      << FormatFixed(static_cast<double>(reply.pending_bytes) / (1 << 20), 1) << " MiB), "
      << reply.mapping_queue << " queued for mapping\n\n";
  if (reply.robots.empty()) {
    out << "robots: none yet\n";
  } else {
    TablePrinter robots({{"MAP"},
                         {"ROBOT"},
                         {"KEYFRAMES", Align::kRight},
                         {"LAST ID", Align::kRight},
                         {"RATE HZ", Align::kRight},
                         {"REJECTS", Align::kRight}});
    for (const core::RobotStatus& robot : reply.robots) {
      robots.AddRow({robot.map_id, robot.robot_id, std::to_string(robot.keyframes_stored),
                     std::to_string(robot.last_keyframe_id), FormatFixed(robot.ingest_rate_hz, 2),
                     std::to_string(robot.rejects)});
    }
    robots.Print(out);
  }
  out << "\n";
  if (reply.reject_counts.empty()) {
    out << "rejects by reason: none\n";
  } else {
    out << "rejects by reason:\n";
    TablePrinter rejects({{"ROBOT"}, {"REASON"}, {"COUNT", Align::kRight}});
    for (const core::RejectCount& count : reply.reject_counts) {
      rejects.AddRow({count.robot_id, std::string(core::RejectReasonName(count.reason)),
                      std::to_string(count.count)});
    }
    rejects.Print(out);
  }
  if (reply.undecodable.empty()) return;
  out << "\nundecodable samples by writer (" << reply.undecodable_total << " in all):\n";
  TablePrinter undecodable(
      {{"WRITER"}, {"TOPIC"}, {"MAP"}, {"ROBOT"}, {"COUNT", Align::kRight}});
  for (const core::UndecodableCount& u : reply.undecodable) {
    undecodable.AddRow({u.writer, std::string(core::SampleKindName(u.kind)),
                        u.map_id.empty() ? "-" : u.map_id, u.robot_id.empty() ? "-" : u.robot_id,
                        std::to_string(u.count)});
  }
  undecodable.Print(out);
}

// What the daemon left out of its reply (it lists what fits the IDL), before --map narrows it.
void PrintOmissions(const core::MapQueryReply& reply, std::ostream& out) {
  if (reply.robot_count > reply.robots.size()) {
    out << "(the daemon listed the " << reply.robots.size() << " most recently seen of its "
        << reply.robot_count << " robots)\n";
  }
  if (reply.reject_pair_count > reply.reject_counts.size()) {
    out << "(the daemon listed the " << reply.reject_counts.size() << " largest of its "
        << reply.reject_pair_count << " reject counts)\n";
  }
}

class StatusCommand : public MapQueryCommand {
 public:
  std::string name() const override { return "status"; }
  std::string synopsis() const override { return "status [--map M]"; }
  std::string summary() const override {
    return "ingest per robot, service totals, rejects by reason";
  }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "only the robots of this map");
  }

  Result<core::MapQueryReply> Query(Client& client, const options::Flags& flags) const override {
    return client.GetStatus();
  }

  void Print(const core::MapQueryReply& reply, const options::Flags& flags, bool json,
             std::ostream& out) const override {
    const std::string& map_id = flags.GetString("map");
    core::MapQueryReply shown = map_id.empty() ? reply : OnlyMap(reply, map_id);
    // The service's counts; 0 when the reply was not made by the daemon's handler: what it lists.
    shown.robot_count = static_cast<uint32_t>(std::max<size_t>(reply.robot_count, reply.robots.size()));
    shown.reject_pair_count =
        static_cast<uint32_t>(std::max<size_t>(reply.reject_pair_count, reply.reject_counts.size()));
    if (json) {
      WriteJson(shown, map_id, out);
    } else {
      PrintTables(shown, out);
      PrintOmissions(reply, out);
    }
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreateStatusCommand() {
  return std::make_unique<StatusCommand>();
}

}  // namespace placegraph::cli
