# placegraph-bench-route: our route search against the Boost Graph Library's Dijkstra on generated
# graphs of 10k, 100k and 1M places, and route round trips over DDS through placegraphd. BGL
# (libboost-graph-dev) is a benchmark-only dependency: without it the benchmark says so and
# prints our figures alone.
find_package(Boost 1.74 QUIET)
add_executable(placegraph-bench-route
  dds_round_trip.cc
  generated_graph.cc
  main.cc)
target_compile_features(placegraph-bench-route PRIVATE cxx_std_20)
target_include_directories(placegraph-bench-route PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph-bench-route PRIVATE
  placegraph_bench_common placegraph_bench_daemon placegraph_routing placegraph_client placegraph_storage_sqlite placegraph_child_process)
if(Boost_FOUND AND EXISTS "${Boost_INCLUDE_DIRS}/boost/graph/compressed_sparse_row_graph.hpp")
  target_sources(placegraph-bench-route PRIVATE bgl_dijkstra.cc)
  target_compile_definitions(placegraph-bench-route PRIVATE PLACEGRAPH_HAVE_BGL)
  target_link_libraries(placegraph-bench-route PRIVATE Boost::headers)
else()
  message(STATUS "placegraph-bench-route: Boost Graph Library not found; the benchmark runs without its baseline")
endif()
