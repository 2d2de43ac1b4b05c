# Map exporters: the map as a Nav2 route graph (GeoJSON) and a Graphviz graph (DOT), drawn from a
# decoded snapshot. Part of the cli layer (ARCHITECTURE.md); `placegraph export` calls them.
placegraph_library(placegraph_export
  SOURCES
    dot_writer.cc
    export_graph.cc
    geojson_writer.cc
  PUBLIC_LIBS placegraph_snapshot placegraph_cli_lib)

placegraph_add_test(placegraph_export_test
  SOURCES
    dot_writer_test.cc
    export_graph_test.cc
  LIBS placegraph_export placegraph_testing
  LABELS cli)

# The Nav2 loader's JSON library reads our GeoJSON (nlohmann-json3-dev; test only, optional).
find_package(nlohmann_json 3 QUIET)
if(nlohmann_json_FOUND)
  placegraph_add_test(placegraph_export_geojson_test
    SOURCES geojson_writer_test.cc
    LIBS placegraph_export nlohmann_json::nlohmann_json
    LABELS cli)
else()
  message(STATUS "nlohmann_json not found: placegraph_export_geojson_test (the Nav2 loader check) is not built")
endif()
