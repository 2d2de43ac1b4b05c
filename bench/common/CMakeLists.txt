# What the benchmarks share: the process's resident memory and the median of rounds.
add_library(placegraph_bench_common STATIC process_memory.cc)
target_compile_features(placegraph_bench_common PUBLIC cxx_std_20)
target_include_directories(placegraph_bench_common PUBLIC ${PROJECT_SOURCE_DIR})

# A placegraphd started for a benchmark, and its client (bench/route, bench/localize_dds).
add_library(placegraph_bench_daemon STATIC served_daemon.cc)
target_compile_features(placegraph_bench_daemon PUBLIC cxx_std_20)
target_include_directories(placegraph_bench_daemon PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph_bench_daemon PUBLIC placegraph_client placegraph_child_process)
