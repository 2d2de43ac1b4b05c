# placegraph_json: a small JSON reader (the CLI's observation files, the tests' view of --json).
placegraph_library(placegraph_json SOURCES json_value.cc)

placegraph_add_test(placegraph_json_test SOURCES json_value_test.cc LIBS placegraph_json LABELS unit)
