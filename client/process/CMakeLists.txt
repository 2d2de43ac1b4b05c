# Child processes: start placegraphd, the CLI or the simulator and wait for them. POSIX only, no
# gtest, so placegraph-eval and the benchmarks link it as tests/testing does.
placegraph_library(placegraph_child_process SOURCES child_process.cc)

placegraph_add_test(placegraph_child_process_test
  SOURCES child_process_test.cc
  LIBS placegraph_child_process
  LABELS unit)
