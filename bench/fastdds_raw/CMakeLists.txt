# placegraph-bench-fastdds-raw: Fast DDS's own throughput for the ingest benchmark's sample sizes
# (a hand-written octet type, no placegraph types or QoS); placegraph-bench-ingest runs it as the
# Fast DDS raw floor.
add_executable(placegraph-bench-fastdds-raw
  main.cc
  octets_type.cc
  raw_participant.cc
  raw_settings.cc)
target_compile_features(placegraph-bench-fastdds-raw PRIVATE cxx_std_20)
target_include_directories(placegraph-bench-fastdds-raw PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph-bench-fastdds-raw PRIVATE
  placegraph_child_process placegraph_options fastrtps fastcdr Threads::Threads)
