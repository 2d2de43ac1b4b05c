#include "client/eval/run_file_replay.h"

#include "client/sim/run_file/run_file.h"

namespace placegraph::eval {

Result<ReplayedRun> ReadRunForReplay(const std::filesystem::path& path) {
  auto simulated = sim::run_file::ReadRunFile(path);
  if (!simulated.ok()) return simulated.status();
  ReplayedRun replayed;
  replayed.world.name = simulated->world_name;
  replayed.world.grid = simulated->truth.grid;
  replayed.world.labels = simulated->truth.labels;
  for (const sim::RoomTruth& room : simulated->truth.rooms) {
    replayed.world.rooms.push_back({room.label, sim::RoomKind::kUnknown, room.name});
  }
  replayed.run = ToEvalRun(std::move(simulated).value());
  return replayed;
}

}  // namespace placegraph::eval
