# placegraphd: options, wiring and the request handlers; main only wires.
placegraph_library(placegraph_daemon
  SOURCES
    config_handler.cc
    daemon.cc
    daemon_options.cc
    edge_handler.cc
    edge_state_intake.cc
    imported_map.cc
    junction_model.cc
    track_association_model.cc
    junctions_handler.cc
    localize_handler.cc
    localize_options.cc
    map_import_handler.cc
    map_query_handler.cc
    map_snapshot_reader.cc
    map_snapshot_writer.cc
    prior_junctions_handler.cc
    resident_memory.cc
    route_handler.cc
    snapshot_handler.cc
  PUBLIC_LIBS placegraph_ingest placegraph_snapshot placegraph_mapping placegraph_grid_forks placegraph_localization placegraph_routing placegraph_options placegraph_storage_api placegraph_transport
  PRIVATE_LIBS placegraph_storage_sqlite placegraph_junction_classifier Threads::Threads)
# "shipped" finds data/junction_model.yml.gz in the source tree when placegraphd runs from its build tree.
target_compile_definitions(placegraph_daemon PRIVATE PLACEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(placegraphd main.cc)
target_link_libraries(placegraphd PRIVATE placegraph_daemon)

# A real SQLite store on a temporary file; no DDS.
placegraph_add_test(map_query_handler_test SOURCES map_query_handler_test.cc
  LIBS placegraph_daemon placegraph_storage_sqlite placegraph_testing LABELS unit)

# The import and snapshot handlers on a real SQLite store: round trip and refused imports.
placegraph_add_test(map_import_handler_test SOURCES map_import_handler_test.cc
  LIBS placegraph_daemon placegraph_storage_sqlite placegraph_testing LABELS unit)

# ParseDaemonArguments, and deploy/placegraphd.conf and README checked against the option table.
placegraph_add_test(daemon_options_test SOURCES daemon_options_test.cc LIBS placegraph_daemon LABELS unit)
if(TARGET daemon_options_test)
  target_compile_definitions(daemon_options_test PRIVATE PLACEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Edge block/open/restrict over a real SQLite store, and routes avoiding what it marks; no DDS.
placegraph_add_test(edge_handler_test SOURCES edge_handler_test.cc
  LIBS placegraph_daemon placegraph_storage_sqlite placegraph_testing LABELS unit)
# Routes over a real SQLite store; no DDS.
placegraph_add_test(route_handler_test SOURCES route_handler_test.cc
  LIBS placegraph_daemon placegraph_storage_sqlite placegraph_testing LABELS unit)
# Localization over a real SQLite store: the path found, each LocalizeError, the map kept until its
# layer changes; no DDS.
placegraph_add_test(localize_handler_test SOURCES localize_handler_test.cc
  LIBS placegraph_daemon placegraph_storage_sqlite placegraph_testing LABELS unit)
# CheckPriorRequest and the prior's way through a real SQLite store to the junctions handler; no DDS.
placegraph_add_test(prior_junctions_handler_test SOURCES prior_junctions_handler_test.cc
  LIBS placegraph_daemon placegraph_storage_sqlite placegraph_testing LABELS unit)
