# Shared test pieces: real child processes, the CLI's JSON, a real placegraphd.
# placegraph_child_process has no gtest so the benchmarks can start placegraphd too.
add_library(placegraph_child_process STATIC child_process.cc)
target_compile_features(placegraph_child_process PUBLIC cxx_std_20)
target_include_directories(placegraph_child_process PUBLIC ${PROJECT_SOURCE_DIR})

if(PLACEGRAPH_BUILD_TESTS)
  add_library(placegraph_testing STATIC daemon_process.cc json_value.cc)
  target_link_libraries(placegraph_testing PUBLIC placegraph_child_process GTest::gtest)
endif()
