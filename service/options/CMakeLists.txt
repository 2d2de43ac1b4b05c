# The flag parser: the daemon, the CLI, the simulator, placegraph-eval, benchmarks and test peers
# link it.
placegraph_library(placegraph_options
  SOURCES
    flags.cc
  PUBLIC_LIBS placegraph_core)

placegraph_add_test(placegraph_options_test
  SOURCES
    flags_test.cc
  LIBS placegraph_options
  LABELS unit)
