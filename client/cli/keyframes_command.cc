// `placegraph keyframes --map M --robot R [--tail N]`: the last N keyframes stored for a robot.
//
// --json prints one object, keyframes in the order the service sent them:
//   {"map_id": "lab", "robot_id": "r1",
//    "keyframes": [{"keyframe_id": 41, "stamp_ns": 1714564800000000000,
//                   "x": 1.5, "y": -0.25, "z": 0, "yaw": 1.5707963, "yaw_deg": 90,
//                   "tracking": "ok", "place_id": 3, "landmarks": 120, "detections": 4}]}
// yaw is in radians (as robots publish it), yaw_deg the same angle in degrees rounded to 1e-6
// (so a published 90° reads 90, not 89.99999999999999); tracking is one
// of "ok", "lost", "relocalized"; place_id 0 means no place yet (the table shows "-").

#include <cmath>
#include <numbers>

#include "client/cli/cell_format.h"
#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "client/cli/table_printer.h"

namespace placegraph::cli {
namespace {

using Align = TablePrinter::Align;

constexpr int64_t kDefaultTail = 20;
constexpr int64_t kMaxTail = 4096;  // the IDL bound of a keyframe list (MapQueryReply)

std::string TrackingName(core::TrackingState tracking) {
  switch (tracking) {
    case core::TrackingState::kOk: return "ok";
    case core::TrackingState::kLost: return "lost";
    case core::TrackingState::kRelocalized: return "relocalized";
  }
  return "unknown";
}

double Degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

void WriteJson(const core::MapQueryReply& reply, const options::Flags& flags, std::ostream& out) {
  JsonWriter json;
  json.BeginObject()
      .Field("map_id", flags.GetString("map"))
      .Field("robot_id", flags.GetString("robot"))
      .Key("keyframes")
      .BeginArray();
  for (const core::KeyframeInfo& keyframe : reply.keyframes) {
    const double yaw = keyframe.pose.yaw();
    json.BeginObject()
        .Field("keyframe_id", keyframe.keyframe_id)
        .Field("stamp_ns", keyframe.stamp_ns)
        .Field("x", keyframe.pose.translation.x())
        .Field("y", keyframe.pose.translation.y())
        .Field("z", keyframe.pose.translation.z())
        .Field("yaw", yaw)
        .Field("yaw_deg", std::round(Degrees(yaw) * 1e6) / 1e6)
        .Field("tracking", TrackingName(keyframe.tracking))
        .Field("place_id", keyframe.place_id)
        .Field("landmarks", keyframe.landmarks)
        .Field("detections", keyframe.detections)
        .EndObject();
  }
  json.EndArray().EndObject();
  out << json.str() << "\n";
}

void PrintTable(const core::MapQueryReply& reply, const options::Flags& flags, std::ostream& out) {
  if (reply.keyframes.empty()) {
    out << "no keyframes stored for robot " << flags.GetString("robot") << " in map "
        << flags.GetString("map") << "\n";
    return;
  }
  TablePrinter table({{"KEYFRAME", Align::kRight},
                      {"STAMP S", Align::kRight},
                      {"X", Align::kRight},
                      {"Y", Align::kRight},
                      {"YAW DEG", Align::kRight},
                      {"TRACKING"},
                      {"PLACE", Align::kRight},
                      {"LANDMARKS", Align::kRight},
                      {"DETECTIONS", Align::kRight}});
  for (const core::KeyframeInfo& keyframe : reply.keyframes) {
    table.AddRow({std::to_string(keyframe.keyframe_id), FormatStampSeconds(keyframe.stamp_ns),
                  FormatFixed(keyframe.pose.translation.x(), 2),
                  FormatFixed(keyframe.pose.translation.y(), 2),
                  FormatFixed(Degrees(keyframe.pose.yaw()), 1), TrackingName(keyframe.tracking),
                  keyframe.place_id == 0 ? "-" : std::to_string(keyframe.place_id),
                  std::to_string(keyframe.landmarks), std::to_string(keyframe.detections)});
  }
  table.Print(out);
}

class KeyframesCommand : public MapQueryCommand {
 public:
  std::string name() const override { return "keyframes"; }
  std::string synopsis() const override { return "keyframes --map M --robot R [--tail N]"; }
  std::string summary() const override {
    return "a robot's newest keyframes: pose, tracking, place, counts";
  }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("map", "", "M", "map id (required)");
    flags->DefineString("robot", "", "R", "robot id (required)");
    flags->DefineInt("tail", kDefaultTail, 1, kMaxTail, "N", "how many of the newest keyframes");
  }
  Status CheckArguments(const options::Flags& flags) const override {
    for (const char* required : {"map", "robot"}) {
      if (flags.GetString(required).empty()) {
        return InvalidArgument(std::string("keyframes needs --") + required);
      }
    }
    return Status::Ok();
  }

  Result<core::MapQueryReply> Query(Client& client, const options::Flags& flags) const override {
    return client.TailKeyframes(flags.GetString("map"), flags.GetString("robot"),
                                static_cast<uint32_t>(flags.GetInt("tail")));
  }

  void Print(const core::MapQueryReply& reply, const options::Flags& flags, bool json,
             std::ostream& out) const override {
    if (json) {
      WriteJson(reply, flags, out);
    } else {
      PrintTable(reply, flags, out);
    }
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreateKeyframesCommand() {
  return std::make_unique<KeyframesCommand>();
}

}  // namespace placegraph::cli
