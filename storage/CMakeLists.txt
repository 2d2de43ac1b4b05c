# Durable map storage. placegraph_storage_api: the MapStoreInterface contract and its options, what
# ingest and the query handlers use; sqlite/: the implementation, linked where a store is created.
placegraph_library(placegraph_storage_api
  SOURCES map_store_interface.cc
  PUBLIC_LIBS placegraph_core)

placegraph_add_test(storage_map_store_options_test
  SOURCES map_store_options_test.cc
  LIBS placegraph_storage_api
  LABELS storage)

add_subdirectory(sqlite)
