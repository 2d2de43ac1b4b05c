#include "bench/common/process_memory.h"

#include <cstdio>
#include <string>

namespace placegraph::bench {

namespace {

ResidentMemory ReadStatusFile(const std::string& path) {
  ResidentMemory memory;
  std::FILE* f = std::fopen(path.c_str(), "r");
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

}  // namespace

ResidentMemory ReadResidentMemory() { return ReadStatusFile("/proc/self/status"); }

ResidentMemory ReadResidentMemoryOf(int pid) { return ReadStatusFile("/proc/" + std::to_string(pid) + "/status"); }

}  // namespace placegraph::bench
