# Query latency: placegraph-bench-cli (`placegraph status` wall time from the command line) and
# placegraph-bench-query (map_query round trips against ddsperf ping/pong), both vendors.
add_library(placegraph_bench_latency STATIC ddsperf_latency.cc)
target_compile_features(placegraph_bench_latency PUBLIC cxx_std_20)
target_include_directories(placegraph_bench_latency PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph_bench_latency PUBLIC placegraph_core placegraph_child_process placegraph_transport)

add_executable(placegraph-bench-cli cli_main.cc)
target_compile_features(placegraph-bench-cli PRIVATE cxx_std_20)
target_link_libraries(placegraph-bench-cli PRIVATE
  placegraph_bench_latency placegraph_bench_fleet placegraph_bench_daemon placegraph_options)
add_dependencies(placegraph-bench-cli placegraphd placegraph)

add_executable(placegraph-bench-query query_main.cc)
target_compile_features(placegraph-bench-query PRIVATE cxx_std_20)
target_link_libraries(placegraph-bench-query PRIVATE
  placegraph_bench_latency placegraph_bench_fleet placegraph_bench_daemon placegraph_options)
add_dependencies(placegraph-bench-query placegraphd)
