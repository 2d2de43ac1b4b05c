# MapStoreInterface on SQLite (CreateSqliteMapStore): schema, migrations, the batch writer and the
# readers. sqlite3.h stays inside this folder: SQLite is a PRIVATE dependency.
placegraph_library(placegraph_storage_sqlite
  SOURCES
    batch_writer.cc
    blob_codec.cc
    category_list_text.cc
    edge_state_store.cc
    junction_layer_reader.cc
    prior_layer_store.cc
    junction_layer_writer.cc
    traversal_times_row.cc
    map_reader.cc
    place_graph_writer.cc
    rebuild_reader.cc
    route_element_reader.cc
    sample_queue.cc
    schema_migrations.cc
    sqlite_database.cc
    sqlite_map_store.cc
    sqlite_statement.cc
    sqlite_status.cc
    stored_rows.cc
    wal_checkpointer.cc
  PUBLIC_LIBS placegraph_storage_api
  PRIVATE_LIBS SQLite::SQLite3 Threads::Threads)

# The tests' robot samples come from tests/testing/keyframe_factory.h (placegraph_testing).
foreach(component blob_codec category_list_text category_vectors_store schema_migrations sqlite_map_store store_writer crash_recovery rebuild_queries
                  junction_layer_store prior_layer_store edge_state_store)
  placegraph_add_test(storage_${component}_test
    SOURCES ${component}_test.cc
    LIBS placegraph_storage_sqlite placegraph_testing
    LABELS storage)
endforeach()
placegraph_add_test(storage_place_graph_test
  SOURCES place_graph_store_test.cc
  LIBS placegraph_storage_sqlite placegraph_testing
  LABELS storage)
