// Run files: a whole simulated run (events per robot and ground truth) in one protobuf
// message on disk. placegraph-sim --run-out writes them; the evaluation tools replay them.
#ifndef PLACEGRAPH_CLIENT_SIM_RUN_FILE_RUN_FILE_H_
#define PLACEGRAPH_CLIENT_SIM_RUN_FILE_RUN_FILE_H_

#include <filesystem>
#include <string>
#include <string_view>

#include "client/sim/simulation_run.h"
#include "service/core/status.h"

namespace placegraph::sim::run_file {

inline constexpr uint32_t kRunFileFormatVersion = 1;

// The file's bytes. Deterministic: the same run gives the same bytes.
std::string SerializeRunFile(const sim::SimulationRun& run);

// INVALID_ARGUMENT when the bytes are no run file, of another format version, or hold
// inconsistent content (an empty event, an unknown enum value, a raster of the wrong size).
Result<sim::SimulationRun> ParseRunFile(std::string_view bytes);

// Writes to a temporary file beside `path` and renames it over `path`, so a reader never
// sees half a file. UNAVAILABLE naming the path when the file cannot be written.
Status WriteRunFile(const sim::SimulationRun& run, const std::filesystem::path& path);

// NOT_FOUND for a missing file, UNAVAILABLE when it cannot be read, else ParseRunFile's errors
// prefixed with the path.
Result<sim::SimulationRun> ReadRunFile(const std::filesystem::path& path);

}  // namespace placegraph::sim::run_file

#endif  // PLACEGRAPH_CLIENT_SIM_RUN_FILE_RUN_FILE_H_
