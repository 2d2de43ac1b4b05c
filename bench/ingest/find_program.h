// Finding a helper program (ddsperf) on PATH.
#ifndef PLACEGRAPH_BENCH_INGEST_FIND_PROGRAM_H_
#define PLACEGRAPH_BENCH_INGEST_FIND_PROGRAM_H_

#include <unistd.h>

#include <cstdlib>
#include <sstream>
#include <string>

namespace placegraph::bench {

// `name` found on PATH, or empty.
inline std::string FindProgram(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path == nullptr ? "/usr/bin" : path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = dir + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_INGEST_FIND_PROGRAM_H_
