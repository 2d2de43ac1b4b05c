# What the benchmarks share: the process's resident memory and the median of rounds.
add_library(placegraph_bench_common STATIC process_memory.cc)
target_compile_features(placegraph_bench_common PUBLIC cxx_std_20)
target_include_directories(placegraph_bench_common PUBLIC ${PROJECT_SOURCE_DIR})
