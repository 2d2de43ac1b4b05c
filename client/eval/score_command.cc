// `placegraph-eval score`: scores the places of a map a running placegraphd keeps (Table I), so
// any map can be scored, not only the simulator's. Ground truth: the room at each keyframe's pose.
//
// The last line is one JSON object:
//   {"map": "lab", "plan": "lab_ipa", "keyframes": 423, "tp": 9, "fp": 1, "fn": 1, "precision": 0.9,
//    "recall": 0.9, "ntn": 10, "rtn": 10, "rr": 0.0}
#include <filesystem>

#include "client/cli/json_writer.h"
#include "client/client.h"
#include "client/eval/daemon_map_reader.h"
#include "client/eval/eval_commands.h"
#include "client/eval/eval_run.h"
#include "client/eval/place_render.h"
#include "client/eval/pose_truth.h"
#include "client/eval/run_flags.h"
#include "client/eval/score_summary.h"
#include "client/eval/score_table.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] = "usage: placegraph-eval score --map M --floorplan F.png [--gt F_gt.png] [flags]\n";

void DefineFlags(cli::Flags& flags) {
  flags.DefineString("map", "", "M", "map id to score");
  DefinePlanFlags(flags, /*with_files=*/true);
  flags.DefineInt("domain", 0, 0, 232, "N", "DDS domain of the placegraphd to read");
  flags.DefineChoice("dds", "fastdds", {"fastdds", "cyclonedds"}, "DDS vendor");
  flags.DefineInt("timeout", 3000, 1, 600000, "MS", "per query");
  flags.DefineString("png", "", "OUT.png", "draw the map's places over the plan");
  DefineOutputFlags(flags);
}

Status Draw(const sim::World& world, const DaemonMap& map, const PlaceScore& score, const std::string& png) {
  std::vector<RenderedKeyframe> keyframes;
  for (const core::KeyframeInfo& k : map.keyframes) {
    auto it = map.map.place_of.find({k.robot_id, k.keyframe_id});
    keyframes.push_back({k.robot_id, k.pose.translation.head<2>(), it == map.map.place_of.end() ? 0 : it->second});
  }
  RenderOptions render;
  render.title = world.name + ": " + std::to_string(score.ntn) + " places, " + std::to_string(score.rtn) + " rooms";
  return RenderPlaces(world, keyframes, map.map.edges, score.nodes, png, render);
}

}  // namespace

int RunScoreCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  cli::Flags flags;
  DefineFlags(flags);
  PlanFiles plan;
  const auto read = [&]() -> Status {
    if (flags.GetString("map").empty()) return InvalidArgument("--map is required");
    auto files = ReadPlanFlags(flags, /*with_files=*/true);
    if (!files.ok()) return files.status();
    plan = *files;
    return Status::Ok();
  };
  if (auto exit_code = ParseCommandLine(flags, args, "score", kUsage, read, out, err)) return *exit_code;
  auto world = LoadPlanWorld(plan, 1);
  if (!world.ok()) {
    err << "placegraph-eval score: " << world.status().ToString() << "\n";
    return kExitFailed;
  }
  ClientOptions client_options;
  client_options.vendor = *transport::ParseVendor(flags.GetString("dds"));
  client_options.domain_id = static_cast<int>(flags.GetInt("domain"));
  client_options.request_timeout = std::chrono::milliseconds(flags.GetInt("timeout"));
  client_options.participant_name = "placegraph-eval-score";
  auto client = Client::Create(client_options);
  if (!client.ok()) {
    err << "placegraph-eval score: " << client.status().ToString() << "\n";
    return kExitFailed;
  }
  const std::string map_id = flags.GetString("map");
  auto map = ReadDaemonMap(**client, map_id);
  if (!map.ok()) {
    err << "placegraph-eval score: " << map.status().ToString() << "\n";
    return kExitFailed;
  }
  const PlaceScore score = ScorePlaces(JoinTruth(KeyframeOrder(*map), TrueRoomsAtPoses(*world, map->keyframes), map->map));
  if (!flags.GetString("png").empty()) {
    if (Status s = Draw(*world, *map, score, flags.GetString("png")); !s.ok()) {
      err << "placegraph-eval score: " << s.ToString() << "\n";
      return kExitFailed;
    }
  }
  if (!flags.GetBool("json")) {
    out << "map '" << map_id << "' on " << world->name << ": " << map->keyframes.size() << " keyframes, "
        << map->places.size() << " places listed\n";
    ScoreTable table("MAP");
    table.AddRow(map_id, score);
    table.Print(out);
  }
  cli::JsonWriter json;
  json.BeginObject()
      .Field("map", map_id)
      .Field("plan", world->name)
      .Field("keyframes", static_cast<uint64_t>(map->keyframes.size()));
  WriteScoreFields(score, json);
  out << json.EndObject().str() << "\n";
  return kExitOk;
}

}  // namespace placegraph::eval
