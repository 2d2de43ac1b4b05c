# Cyclone DDS adapter of TransportInterface (C API: Debian 12 has no Cyclone C++ binding).
# Cyclone and the idlc types stay in this folder: both are PRIVATE to placegraph_transport_cyclonedds.
find_package(CycloneDDS 0.10 REQUIRED)  # CycloneDDS::ddsc and idlc_generate (needs cyclonedds-tools)

# C types generated from the IDL at build time (never committed), into this folder's build
# directory: fastddsgen's header has the same name (placegraph.h) and lives in fastdds/generated.
# idlc_generate makes an INTERFACE target whose sources every consumer would compile again; one
# static library compiles them once.
idlc_generate(TARGET placegraph_idl_cyclonedds_sources FILES ${PROJECT_SOURCE_DIR}/idl/placegraph.idl)
get_target_property(PLACEGRAPH_CYCLONEDDS_GEN_FILES placegraph_idl_cyclonedds_sources INTERFACE_SOURCES)
add_library(placegraph_idl_cyclonedds STATIC ${PLACEGRAPH_CYCLONEDDS_GEN_FILES})
add_dependencies(placegraph_idl_cyclonedds placegraph_idl_cyclonedds_sources_generate)
target_include_directories(placegraph_idl_cyclonedds PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(placegraph_idl_cyclonedds PUBLIC CycloneDDS::ddsc)
# Generated code is not ours to fix; its warnings would drown ours.
target_compile_options(placegraph_idl_cyclonedds PRIVATE -w)

# The CYCLONEDDS_URI check alone: no generated types, so the raw test peers of
# service/transport/testing (which hold unbounded twins of the types) can use it too.
placegraph_library(placegraph_cyclonedds_loopback_guard
  SOURCES loopback_guard.cc network_settings.cc
  PUBLIC_LIBS placegraph_transport_api)

placegraph_library(placegraph_transport_cyclonedds
  SOURCES
    deserialization_log.cc
    endpoint_qos.cc
    participant.cc
    edge_conversions.cc
    map_transfer_conversions.cc
    query_conversions.cc
    reader_thread.cc
    sample_codec.cc
    security_properties.cc
    topic_conversions.cc
  PUBLIC_LIBS placegraph_transport_api
  PRIVATE_LIBS placegraph_idl_cyclonedds placegraph_cyclonedds_loopback_guard CycloneDDS::ddsc
               Threads::Threads)

placegraph_add_test(cyclonedds_loopback_guard_test
  SOURCES loopback_guard_test.cc
  LIBS placegraph_transport placegraph_cyclonedds_loopback_guard GTest::gmock
  LABELS dds)

placegraph_add_test(cyclonedds_conversions_test
  SOURCES conversions_test.cc
  LIBS placegraph_transport_cyclonedds placegraph_idl_cyclonedds)

placegraph_add_test(cyclonedds_deserialization_log_test
  SOURCES deserialization_log_test.cc
  LIBS placegraph_transport_cyclonedds CycloneDDS::ddsc)
