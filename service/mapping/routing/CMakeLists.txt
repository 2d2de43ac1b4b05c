# Route search over a map's places and junctions (README "Routes"): the graph in contiguous arrays,
# Dijkstra and A*, goals, directions. Algorithms only: no DDS, no SQLite.
placegraph_library(placegraph_routing
  SOURCES
    localizable_cost.cc
    route_directions.cc
    route_goal.cc
    route_graph.cc
    route_options.cc
    route_search.cc
  PUBLIC_LIBS placegraph_core)

foreach(component frontier_heap localizable_cost route_directions route_goal route_graph route_options route_search)
  placegraph_add_test(placegraph_routing_${component}_test
    SOURCES ${component}_test.cc
    LIBS placegraph_routing
    LABELS mapping)
endforeach()
