#include "client/sim/run_file/run_file.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include "client/sim/run_file/run_file_codec.h"

namespace placegraph::sim::run_file {
namespace {

proto::RunFile ToProto(const sim::SimulationRun& run) {
  proto::RunFile out;
  out.set_format_version(kRunFileFormatVersion);
  out.set_world_name(run.world_name);
  out.set_map_id(run.map_id);
  out.set_seed(run.seed);
  for (const sim::RobotRun& robot : run.robots) {
    proto::RobotRun* r = out.add_robots();
    r->set_robot_id(robot.robot_id);
    for (const sim::SimulationEvent& e : robot.events) run_file::ToProto(e, r->add_events());
    for (const sim::KeyframeTruth& k : robot.keyframes) run_file::ToProto(k, r->add_keyframes());
  }
  run_file::ToProto(run.truth, out.mutable_truth());
  return out;
}

Result<sim::SimulationRun> FromProto(const proto::RunFile& in) {
  if (in.format_version() != kRunFileFormatVersion) {
    return InvalidArgument("run file format version " + std::to_string(in.format_version()) + ", this reader reads " +
                           std::to_string(kRunFileFormatVersion));
  }
  sim::SimulationRun run;
  run.world_name = in.world_name();
  run.map_id = in.map_id();
  run.seed = in.seed();
  for (const proto::RobotRun& r : in.robots()) {
    sim::RobotRun robot;
    robot.robot_id = r.robot_id();
    for (const proto::Event& e : r.events()) {
      Result<sim::SimulationEvent> event = run_file::FromProto(e);
      if (!event.ok()) return InvalidArgument(robot.robot_id + ": " + event.status().message());
      robot.events.push_back(std::move(event).value());
    }
    for (const proto::KeyframeTruth& k : r.keyframes()) {
      Result<sim::KeyframeTruth> truth = run_file::FromProto(k);
      if (!truth.ok()) return InvalidArgument(robot.robot_id + ": " + truth.status().message());
      robot.keyframes.push_back(std::move(truth).value());
    }
    run.robots.push_back(std::move(robot));
  }
  Result<sim::GroundTruth> truth = run_file::FromProto(in.truth());
  if (!truth.ok()) return truth.status();
  run.truth = std::move(truth).value();
  return run;
}

}  // namespace

std::string SerializeRunFile(const sim::SimulationRun& run) {
  const proto::RunFile message = ToProto(run);
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    message.SerializeToCodedStream(&coded);
  }
  return bytes;
}

Result<sim::SimulationRun> ParseRunFile(std::string_view bytes) {
  proto::RunFile message;
  if (!message.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    return InvalidArgument("not a run file (protobuf parse failed)");
  }
  return FromProto(message);
}

Status WriteRunFile(const sim::SimulationRun& run, const std::filesystem::path& path) {
  const std::string bytes = SerializeRunFile(run);
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return Unavailable("cannot write run file '" + temporary.string() + "'");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) return Unavailable("writing run file '" + temporary.string() + "' failed");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    return Unavailable("cannot rename '" + temporary.string() + "' to '" + path.string() + "'");
  }
  return Status::Ok();
}

Result<sim::SimulationRun> ReadRunFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return NotFound("run file '" + path.string() + "' does not exist");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Unavailable("cannot open run file '" + path.string() + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return Unavailable("reading run file '" + path.string() + "' failed");
  Result<sim::SimulationRun> run = ParseRunFile(buffer.str());
  if (!run.ok()) return Status(run.status().code(), path.string() + ": " + run.status().message());
  return run;
}

}  // namespace placegraph::sim::run_file
