# placegraph_json: a small JSON reader (the CLI's observation files, the tests' view of --json).
placegraph_library(placegraph_json SOURCES json_value.cc)
