# The flag parser and the option tables (key, member, comment) that options structs keep next to
# themselves: the daemon, the CLI, the simulator, placegraph-eval, benchmarks and test peers link it.
placegraph_library(placegraph_options
  SOURCES
    config_file.cc
    flags.cc
    option_table.cc
  PUBLIC_LIBS placegraph_core)

placegraph_add_test(placegraph_options_test
  SOURCES
    config_file_test.cc
    flags_test.cc
    option_table_test.cc
  LIBS placegraph_options
  LABELS unit)
