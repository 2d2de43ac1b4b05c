// One restart of a stored map, measured in a process of its own so its peak memory is the
// restart's alone: the parent runs this binary again in --rebuild-only mode and reads one line.
#ifndef PLACEGRAPH_BENCH_RESTART_RESTART_PROBE_H_
#define PLACEGRAPH_BENCH_RESTART_RESTART_PROBE_H_

#include <cstdint>
#include <string>

#include "service/core/status.h"

namespace placegraph::bench {

struct RestartFigures {
  uint64_t keyframes = 0;     // in the map, as the store counts them
  double wall_s = 0;          // MappingWorker::Rebuild, start to end
  double cpu_s = 0;           // ... the CPU time of every thread of the process meanwhile
  double opened_rss_mib = 0;  // resident once the store is open, before Rebuild
  double peak_rss_mib = 0;    // the process's peak (VmHWM) after Rebuild
  double rss_mib = 0;         // resident after Rebuild, the worker ready to map (VmRSS, heap trimmed)
};

// The child's side: opens the store at `path` as placegraphd does, creates the mapping worker of
// `map_id` with the default segmenter, times Rebuild and prints the figures as one line.
// Returns the process's exit code (0, or 1 with the error on stderr).
int RunRebuildOnly(const std::string& path, const std::string& map_id);

// The parent's side: runs `self --rebuild-only path map_id` (its output under `log_prefix`) and
// reads that line. Errors: the child failed or printed no such line (its stderr in the message).
Result<RestartFigures> RestartInChild(const std::string& self, const std::string& path, const std::string& map_id,
                                      const std::string& log_prefix);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_RESTART_RESTART_PROBE_H_
