# Shared test pieces: a real placegraphd, the CLI's JSON, valid robot samples (keyframe_factory.h).
# Unit tests beside the code link it as the integration tests do; the child-process helper it
# builds on is client/process (placegraph_child_process), which placegraph-eval and bench link too.
add_library(placegraph_testing STATIC daemon_process.cc keyframe_factory.h)
target_compile_features(placegraph_testing PUBLIC cxx_std_20)
target_include_directories(placegraph_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph_testing PUBLIC placegraph_child_process placegraph_json placegraph_core GTest::gtest)
