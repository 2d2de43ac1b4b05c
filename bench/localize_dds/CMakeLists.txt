# placegraph-bench-localize-dds: localize round trips over DDS through placegraphd on a 1,000-junction
# map, against the same request refused before the search (the floor), for each vendor.
add_executable(placegraph-bench-localize-dds main.cc)
target_compile_features(placegraph-bench-localize-dds PRIVATE cxx_std_20)
target_include_directories(placegraph-bench-localize-dds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph-bench-localize-dds PRIVATE
  placegraph_bench_common placegraph_bench_daemon placegraph_sim placegraph_client placegraph_child_process)
add_dependencies(placegraph-bench-localize-dds placegraphd)
