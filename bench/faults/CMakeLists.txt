# placegraph-bench-faults: placegraphd and robots in a private network namespace under UDP loss,
# a cut link, kill -9 restarts and a backlog built while the daemon was down.
# Robots publishing at a fixed rate, one participant each (also placegraph-bench-cli's fleet).
add_library(placegraph_bench_fleet STATIC robot_fleet.cc)
target_compile_features(placegraph_bench_fleet PUBLIC cxx_std_20)
target_include_directories(placegraph_bench_fleet PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph_bench_fleet PUBLIC placegraph_client placegraph_bench_samples)

add_executable(placegraph-bench-faults
  daemon_under_test.cc
  fault_report.cc
  main.cc
  private_network.cc
  scenario.cc
  stored_keyframes.cc)
target_compile_features(placegraph-bench-faults PRIVATE cxx_std_20)
target_include_directories(placegraph-bench-faults PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(placegraph-bench-faults PRIVATE PLACEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(placegraph-bench-faults PRIVATE
  placegraph_bench_daemon placegraph_bench_fleet placegraph_bench_samples placegraph_client placegraph_child_process placegraph_options
  SQLite::SQLite3)
add_dependencies(placegraph-bench-faults placegraphd)

# The short form in the test suite: 5 robots, 30 % UDP loss for 10 s and two kill -9 restarts,
# per vendor; every acknowledged keyframe stored exactly once, integrity_check ok after each
# restart. Needs root for its namespace (skips without). Measured: about 25 s per vendor.
if(PLACEGRAPH_BUILD_TESTS)
  add_test(NAME faults_short_fastdds COMMAND placegraph-bench-faults --ci --dds fastdds --domain 230)
  add_test(NAME faults_short_cyclonedds COMMAND placegraph-bench-faults --ci --dds cyclonedds --domain 231)
  placegraph_set_test_environment(faults_short_fastdds 230 90 "integration;dds;faults")
  placegraph_set_test_environment(faults_short_cyclonedds 231 90 "integration;dds;faults")
  # The regression test of the Fast DDS receive-thread starvation: 20 robots' backlog (4,000
  # keyframes) taken in by a restarted daemon within 30 s. Measured before the fix 112 s for
  # 6,000, after it 17 s.
  add_test(NAME faults_backlog_fastdds COMMAND placegraph-bench-faults --dds fastdds --domain 232
    --scenarios backlog --backlog-robots 20 --backlog 200 --down-s 5 --drain-s 30)
  placegraph_set_test_environment(faults_backlog_fastdds 232 120 "integration;dds;faults")
  set_tests_properties(faults_short_fastdds faults_short_cyclonedds faults_backlog_fastdds PROPERTIES SKIP_RETURN_CODE 77)
endif()
