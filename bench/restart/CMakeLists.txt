# The laser scan a robot of the synthetic floor takes (the restart and soak benchmarks send it).
add_library(placegraph_bench_room_scan STATIC room_scan.cc)
target_compile_features(placegraph_bench_room_scan PUBLIC cxx_std_20)
target_include_directories(placegraph_bench_room_scan PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph_bench_room_scan PUBLIC placegraph_core)

# placegraph-bench-restart: rebuild time and peak memory of a daemon restart at two map sizes.
# It sweeps the mapping benchmark's synthetic floor and runs itself again for each restart.
add_executable(placegraph-bench-restart
  main.cc
  restart_probe.cc
  stored_map.cc)
target_compile_features(placegraph-bench-restart PRIVATE cxx_std_20)
target_include_directories(placegraph-bench-restart PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph-bench-restart PRIVATE
  placegraph_bench_synthetic_floor placegraph_bench_room_scan placegraph_bench_common placegraph_ingest placegraph_storage_sqlite placegraph_mapping placegraph_child_process placegraph_options)
