# Durable map storage: the MapStoreInterface contract and its SQLite implementation.
# sqlite3.h stays inside this folder: SQLite is a PRIVATE dependency.
placegraph_library(placegraph_storage
  SOURCES
    map_store_interface.cc
    sqlite/batch_writer.cc
    sqlite/blob_codec.cc
    sqlite/map_reader.cc
    sqlite/place_graph_writer.cc
    sqlite/rebuild_reader.cc
    sqlite/sample_queue.cc
    sqlite/schema_migrations.cc
    sqlite/sqlite_database.cc
    sqlite/sqlite_map_store.cc
    sqlite/sqlite_statement.cc
    sqlite/sqlite_status.cc
    sqlite/stored_rows.cc
    sqlite/wal_checkpointer.cc
  PUBLIC_LIBS placegraph_core
  PRIVATE_LIBS SQLite::SQLite3 Threads::Threads)

placegraph_add_test(storage_map_store_options_test
  SOURCES map_store_options_test.cc
  LIBS placegraph_storage
  LABELS storage)
placegraph_add_test(storage_blob_codec_test
  SOURCES sqlite/blob_codec_test.cc
  LIBS placegraph_storage
  LABELS storage)
placegraph_add_test(storage_schema_migrations_test
  SOURCES sqlite/schema_migrations_test.cc
  LIBS placegraph_storage
  LABELS storage)
placegraph_add_test(storage_sqlite_map_store_test
  SOURCES sqlite/sqlite_map_store_test.cc
  LIBS placegraph_storage
  LABELS storage)
placegraph_add_test(storage_store_writer_test
  SOURCES sqlite/store_writer_test.cc
  LIBS placegraph_storage
  LABELS storage)
placegraph_add_test(storage_crash_recovery_test
  SOURCES sqlite/crash_recovery_test.cc
  LIBS placegraph_storage
  LABELS storage)
placegraph_add_test(storage_rebuild_queries_test
  SOURCES sqlite/rebuild_queries_test.cc
  LIBS placegraph_storage
  LABELS storage)
placegraph_add_test(storage_place_graph_test
  SOURCES sqlite/place_graph_store_test.cc
  LIBS placegraph_storage
  LABELS storage)

add_subdirectory(proto)
