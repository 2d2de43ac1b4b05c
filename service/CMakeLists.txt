add_subdirectory(core)
add_subdirectory(transport)
add_subdirectory(ingest)
add_subdirectory(daemon)
