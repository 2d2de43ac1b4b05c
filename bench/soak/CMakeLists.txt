# placegraph-bench-soak: placegraphd under a patrolling fleet for minutes; ingest rate, map_query
# latency under load and the daemon's memory every minute.
add_executable(placegraph-bench-soak main.cc patrol_fleet.cc query_probe.cc)
target_compile_features(placegraph-bench-soak PRIVATE cxx_std_20)
target_link_libraries(placegraph-bench-soak PRIVATE
  placegraph_bench_daemon placegraph_bench_common placegraph_bench_synthetic_floor placegraph_bench_room_scan
  placegraph_client placegraph_options)
add_dependencies(placegraph-bench-soak placegraphd)

# The short form: 4 robots for one minute; it must exit 0 (every keyframe sent acknowledged, map
# queries answered) and end with its JSON line.
if(PLACEGRAPH_BUILD_TESTS)
  add_test(NAME bench_soak_short COMMAND sh -c
    "$<TARGET_FILE:placegraph-bench-soak> --minutes 1 --robots 4 --domain 113 > soak.out && tail -n 1 soak.out | grep '^{\"benchmark\":\"soak\"'")
  placegraph_set_test_environment(bench_soak_short 113 150 "integration;dds;bench")
endif()
