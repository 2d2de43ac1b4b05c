// This process's resident memory as /proc/self/status tells it: now (VmRSS) and at its peak
// (VmHWM), or another process's. The benchmarks print it beside their timings.
#ifndef PLACEGRAPH_BENCH_COMMON_PROCESS_MEMORY_H_
#define PLACEGRAPH_BENCH_COMMON_PROCESS_MEMORY_H_

namespace placegraph::bench {

struct ResidentMemory {
  double now_mib = 0;   // VmRSS
  double peak_mib = 0;  // VmHWM: the most this process ever held
};

// Zeros when /proc cannot tell.
ResidentMemory ReadResidentMemory();
// Another process's (the soak reads placegraphd's); zeros when /proc cannot tell.
ResidentMemory ReadResidentMemoryOf(int pid);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_COMMON_PROCESS_MEMORY_H_
