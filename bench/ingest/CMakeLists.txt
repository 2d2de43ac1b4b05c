# The keyframes and detection sets the ingest and fault benchmarks publish (sample_set.h).
add_library(placegraph_bench_samples STATIC sample_set.cc)
target_compile_features(placegraph_bench_samples PUBLIC cxx_std_20)
target_include_directories(placegraph_bench_samples PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph_bench_samples PUBLIC placegraph_core)

# placegraph-bench-ingest: end-to-end committed keyframes/s against the SQLite, DDS and round-trip
# floors, for each DDS vendor.
add_executable(placegraph-bench-ingest
  dds_floor.cc
  end_to_end.cc
  main.cc
  raw_floor.cc
  round_trip_floor.cc
  security_comparison.cc
  sqlite_floor.cc
  vendor_report.cc)
target_compile_features(placegraph-bench-ingest PRIVATE cxx_std_20)
target_link_libraries(placegraph-bench-ingest PRIVATE
  placegraph_client placegraph_storage_sqlite placegraph_child_process placegraph_options
  placegraph_transport placegraph_bench_common placegraph_bench_latency placegraph_bench_samples SQLite::SQLite3)
add_dependencies(placegraph-bench-ingest placegraphd placegraph-bench-fastdds-raw)
