# placegraph-bench-separations: edge separations after a junction layer change, the update that
# localizes only the reachable edges against the full computation, on generated layers.
add_executable(placegraph-bench-separations main.cc ${PROJECT_SOURCE_DIR}/bench/localize/generated_junction_map.cc)
target_compile_features(placegraph-bench-separations PRIVATE cxx_std_20)
target_include_directories(placegraph-bench-separations PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph-bench-separations PRIVATE placegraph_bench_common placegraph_localization)
