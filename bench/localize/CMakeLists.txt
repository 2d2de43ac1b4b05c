# placegraph-bench-localize: the path localizer's search on generated junction layers of 1k, 10k
# and 100k junctions, against its exhaustive enumerator on the same queries where that is feasible.
add_executable(placegraph-bench-localize
  generated_junction_map.cc
  main.cc
  search_figures.cc)
target_compile_features(placegraph-bench-localize PRIVATE cxx_std_20)
target_include_directories(placegraph-bench-localize PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph-bench-localize PRIVATE placegraph_bench_common placegraph_localization)
