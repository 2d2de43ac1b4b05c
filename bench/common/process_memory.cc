#include "bench/common/process_memory.h"

#include <cstdio>

namespace placegraph::bench {

ResidentMemory ReadResidentMemory() {
  ResidentMemory memory;
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (f == nullptr) return memory;
  char line[256];
  double kib = 0;
  while (std::fgets(line, sizeof line, f) != nullptr) {
    if (std::sscanf(line, "VmRSS: %lf kB", &kib) == 1) memory.now_mib = kib / 1024;
    if (std::sscanf(line, "VmHWM: %lf kB", &kib) == 1) memory.peak_mib = kib / 1024;
  }
  std::fclose(f);
  return memory;
}

}  // namespace placegraph::bench
