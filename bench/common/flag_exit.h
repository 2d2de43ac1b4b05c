// How every benchmark answers its command line: a bad flag prints the message and the flag list
// (exit 2), --help the usage (exit 0); otherwise the benchmark runs.
#ifndef PLACEGRAPH_BENCH_COMMON_FLAG_EXIT_H_
#define PLACEGRAPH_BENCH_COMMON_FLAG_EXIT_H_

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "service/options/flags.h"

namespace placegraph::bench {

// Parses argv into `flags` (which defines "help"); the exit code when the program should stop.
inline std::optional<int> ParseFlagsOrExit(options::Flags& flags, int argc, char** argv, const char* program) {
  if (Status s = flags.Parse(std::vector<std::string>(argv + 1, argv + argc)); !s.ok()) {
    std::fprintf(stderr, "%s\n%s", s.message().c_str(), flags.Describe().c_str());
    return 2;
  }
  if (flags.GetBool("help")) {
    std::printf("usage: %s [flags]\n%s", program, flags.Describe().c_str());
    return 0;
  }
  return std::nullopt;
}

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_COMMON_FLAG_EXIT_H_
