// A run file (placegraph-sim --run-out, client/sim/run_file) opened for scoring: the run as the harness
// lays it out and the world it was made in. `placegraph-eval score --run` calls it.
#ifndef PLACEGRAPH_CLIENT_EVAL_RUN_FILE_REPLAY_H_
#define PLACEGRAPH_CLIENT_EVAL_RUN_FILE_REPLAY_H_

#include <filesystem>

#include "client/eval/eval_run.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::eval {

struct ReplayedRun {
  EvalRun run;
  sim::World world;  // the run's grid, room labels and rooms (no landmarks: drawing and scoring only)
};

// Errors: sim::run_file::ReadRunFile's (NOT_FOUND, UNAVAILABLE, INVALID_ARGUMENT naming the file).
Result<ReplayedRun> ReadRunForReplay(const std::filesystem::path& path);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_RUN_FILE_REPLAY_H_
