# Benchmarks: each prints its figures as ratios against floors measured in the same run and ends
# with one JSON line.
add_subdirectory(cli)
add_subdirectory(common)
add_subdirectory(fastdds_raw)
add_subdirectory(faults)
add_subdirectory(ingest)
add_subdirectory(junctions)
add_subdirectory(localize)
add_subdirectory(localize_dds)
add_subdirectory(mapping)
add_subdirectory(restart)
add_subdirectory(route)
add_subdirectory(separations)
