# The synthetic floor both the mapping and the restart benchmarks sweep.
add_library(placegraph_bench_synthetic_floor STATIC synthetic_floor.cc)
target_compile_features(placegraph_bench_synthetic_floor PUBLIC cxx_std_20)
target_include_directories(placegraph_bench_synthetic_floor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph_bench_synthetic_floor PUBLIC placegraph_core)

# placegraph-bench-mapping: per-keyframe segmenter cost at 1k vs 1M keyframes.
add_executable(placegraph-bench-mapping main.cc)
target_link_libraries(placegraph-bench-mapping PRIVATE
  placegraph_bench_synthetic_floor placegraph_bench_common placegraph_mapping placegraph_options)
