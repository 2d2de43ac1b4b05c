# The C++ client library (placegraph::Client): robots, the CLI, the simulator and tests use it.
placegraph_library(placegraph_client
  SOURCES client.cc map_layer_query.cc snapshot_transfer.cc
  PUBLIC_LIBS placegraph_transport Threads::Threads)

add_subdirectory(json)
add_subdirectory(process)
add_subdirectory(export)
add_subdirectory(cli)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(replay)
add_subdirectory(train)
add_subdirectory(eval)
