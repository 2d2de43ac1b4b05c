// `placegraph-eval score`: scores the places of a map a running placegraphd keeps (Table I), so
// any map can be scored, not only one made in-process. The keyframes and their places come from
// map_query (LIST_KEYFRAMES, LIST_PLACES); each keyframe's true room from the run file that fed
// the map (--run), else from the floor plan's room at the keyframe's reported pose.
//
// The last line is one JSON object:
//   {"map": "lab", "plan": "lab_ipa", "truth": "run", "keyframes": 423, "tp": 9, "fp": 1, "fn": 1,
//    "precision": 0.9, "recall": 0.9, "ntn": 10, "rtn": 10, "rr": 0.0}
#include <filesystem>

#include "client/cli/json_writer.h"
#include "client/client.h"
#include "client/eval/daemon_map_reader.h"
#include "client/eval/eval_commands.h"
#include "client/eval/eval_run.h"
#include "client/eval/place_render.h"
#include "client/eval/pose_truth.h"
#include "client/eval/run_file_replay.h"
#include "client/eval/run_flags.h"
#include "client/eval/score_summary.h"
#include "client/eval/score_table.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] =
    "usage: placegraph-eval score --run RUN.pb [--map M] [flags]\n"
    "       placegraph-eval score --map M --floorplan F.png [--gt F_gt.png] [flags]\n";

void DefineFlags(options::Flags& flags) {
  flags.DefineString("map", "", "M", "map id to score (default with --run: the run's map id)");
  flags.DefineString("run", "", "FILE", "run file that fed the map (placegraph-sim --run-out): its ground truth");
  DefinePlanFlags(flags, /*with_files=*/true);
  flags.DefineInt("domain", 0, 0, 232, "N", "DDS domain of the placegraphd to read");
  flags.DefineChoice("dds", "fastdds", {"fastdds", "cyclonedds"}, "DDS vendor");
  flags.DefineInt("timeout", 3000, 1, 600000, "MS", "per query");
  flags.DefineString("png", "", "OUT.png", "draw the map's places over the plan");
  DefineOutputFlags(flags);
}

// Where the ground truth comes from: a run file, or a floor plan's rooms at the reported poses.
struct Truth {
  sim::World world;
  std::string map_id;
  std::map<core::KeyframeRef, uint32_t> run_rooms;  // empty without a run file
  bool from_run = false;
};

Result<Truth> LoadTruth(const options::Flags& flags, const PlanFiles& plan) {
  Truth truth;
  truth.map_id = flags.GetString("map");
  if (flags.GetString("run").empty()) {
    auto world = LoadPlanWorld(plan, 1);
    if (!world.ok()) return world.status();
    truth.world = std::move(world).value();
    return truth;
  }
  auto replayed = ReadRunForReplay(flags.GetString("run"));
  if (!replayed.ok()) return replayed.status();
  truth.world = std::move(replayed->world);
  truth.run_rooms = std::move(replayed->run.true_rooms);
  truth.from_run = true;
  if (truth.map_id.empty()) truth.map_id = replayed->run.map_id;
  return truth;
}

Status Draw(const sim::World& world, const DaemonMap& map, const PlaceScore& score, const std::string& png) {
  std::vector<RenderedKeyframe> keyframes;
  for (const core::KeyframeInfo& k : map.keyframes) {
    auto it = map.map.place_of.find({k.robot_id, k.keyframe_id});
    keyframes.push_back({k.robot_id, k.pose.translation.head<2>(), it == map.map.place_of.end() ? 0 : it->second,
                         k.tracking == core::TrackingState::kRelocalized});
  }
  RenderOptions render;
  render.title = world.name + ": " + std::to_string(score.ntn) + " places, " + std::to_string(score.rtn) + " rooms";
  return RenderPlaces(world, keyframes, map.map.edges, score.nodes, png, render);
}

int Fail(std::ostream& err, const Status& status) {
  err << "placegraph-eval score: " << status.ToString() << "\n";
  return kExitFailed;
}

}  // namespace

int RunScoreCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  options::Flags flags;
  DefineFlags(flags);
  PlanFiles plan;
  const auto read = [&]() -> Status {
    if (!flags.GetString("run").empty()) return Status::Ok();
    if (flags.GetString("map").empty()) return InvalidArgument("--map is required without --run");
    auto files = ReadPlanFlags(flags, /*with_files=*/true);
    if (!files.ok()) return files.status();
    plan = *files;
    return Status::Ok();
  };
  if (auto exit_code = ParseCommandLine(flags, args, "score", kUsage, read, out, err)) return *exit_code;
  auto truth = LoadTruth(flags, plan);
  if (!truth.ok()) return Fail(err, truth.status());

  ClientOptions client_options;
  client_options.vendor = *transport::ParseVendor(flags.GetString("dds"));
  client_options.domain_id = static_cast<int>(flags.GetInt("domain"));
  client_options.request_timeout = std::chrono::milliseconds(flags.GetInt("timeout"));
  client_options.participant_name = "placegraph-eval-score";
  auto client = Client::Create(client_options);
  if (!client.ok()) return Fail(err, client.status());
  auto map = ReadDaemonMap(**client, truth->map_id);
  if (!map.ok()) return Fail(err, map.status());

  // A keyframe the run file does not hold (another robot fed the map too) takes its pose's room.
  std::map<core::KeyframeRef, uint32_t> rooms = TrueRoomsAtPoses(truth->world, map->keyframes);
  for (const auto& [ref, room] : truth->run_rooms) {
    if (auto it = rooms.find(ref); it != rooms.end()) it->second = room;
  }
  const PlaceScore score = ScorePlaces(JoinTruth(KeyframeOrder(*map), rooms, map->map));
  if (!flags.GetString("png").empty()) {
    if (Status s = Draw(truth->world, *map, score, flags.GetString("png")); !s.ok()) return Fail(err, s);
  }
  if (!flags.GetBool("json")) {
    out << "map '" << truth->map_id << "' on " << truth->world.name << ": " << map->keyframes.size()
        << " keyframes, " << map->places.size() << " places listed, true rooms from "
        << (truth->from_run ? "the run file" : "the poses") << "\n";
    ScoreTable table("MAP");
    table.AddRow(truth->map_id, score);
    table.Print(out);
  }
  cli::JsonWriter json;
  json.BeginObject()
      .Field("map", truth->map_id)
      .Field("plan", truth->world.name)
      .Field("truth", truth->from_run ? "run" : "poses")
      .Field("keyframes", static_cast<uint64_t>(map->keyframes.size()));
  WriteScoreFields(score, json);
  out << json.EndObject().str() << "\n";
  return kExitOk;
}

}  // namespace placegraph::eval
