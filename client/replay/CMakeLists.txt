# CARMEN log replay: the log reader (zlib), the plan of keyframes and scans it becomes, and
# placegraph-replay-carmen, which publishes that plan through placegraph::Client like a robot.
find_package(ZLIB REQUIRED)

placegraph_library(placegraph_replay
  SOURCES
    carmen_log.cc
    gzip_lines.cc
    laser_geometry.cc
    replay_plan.cc
    scan_occupancy.cc
  PUBLIC_LIBS placegraph_sim
  PRIVATE_LIBS ZLIB::ZLIB)

foreach(component carmen_log replay_plan scan_occupancy)
  placegraph_add_test(placegraph_replay_${component}_test
    SOURCES ${component}_test.cc
    LIBS placegraph_replay ZLIB::ZLIB
    LABELS replay)
endforeach()

add_executable(placegraph-replay-carmen replay_main.cc)
target_compile_features(placegraph-replay-carmen PRIVATE cxx_std_20)
target_link_libraries(placegraph-replay-carmen PRIVATE placegraph_replay placegraph_client placegraph_options)
