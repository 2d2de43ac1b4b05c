# placegraph-bench-mapping: per-keyframe segmenter cost at 1k vs 1M keyframes.
add_executable(placegraph-bench-mapping main.cc synthetic_floor.cc)
target_compile_features(placegraph-bench-mapping PRIVATE cxx_std_20)
target_include_directories(placegraph-bench-mapping PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph-bench-mapping PRIVATE placegraph_mapping placegraph_cli_lib)
