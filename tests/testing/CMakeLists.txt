# Shared test pieces: real child processes, the CLI's JSON, a real placegraphd.
add_library(placegraph_testing STATIC child_process.cc daemon_process.cc json_value.cc)
target_compile_features(placegraph_testing PUBLIC cxx_std_20)
target_include_directories(placegraph_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph_testing PUBLIC GTest::gtest)
