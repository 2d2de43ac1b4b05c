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

# The CYCLONEDDS_URI check alone: no generated types, so raw test peers can use it too.
placegraph_library(placegraph_cyclonedds_loopback_guard
  SOURCES loopback_guard.cc network_settings.cc
  PUBLIC_LIBS placegraph_transport_api)

placegraph_library(placegraph_transport_cyclonedds
  SOURCES
    conversions.cc
    cyclonedds_transport.cc
    endpoint_qos.cc
    ingest_conversions.cc
    map_query_conversions.cc
    participant.cc
    query_conversions.cc
    reader_thread.cc
    wire_fields.cc
  PUBLIC_LIBS placegraph_transport_api
  # placegraph_transport_fastdds for its vendor-neutral ServiceClient only (fastdds/service_client.h).
  PRIVATE_LIBS placegraph_idl_cyclonedds placegraph_cyclonedds_loopback_guard CycloneDDS::ddsc
               placegraph_transport_fastdds Threads::Threads)

add_subdirectory(testing)

placegraph_add_test(cyclonedds_conversions_test
  SOURCES conversions_test.cc
  LIBS placegraph_transport_cyclonedds placegraph_idl_cyclonedds GTest::gmock)

placegraph_add_test(cyclonedds_loopback_guard_test
  SOURCES loopback_guard_test.cc
  LIBS placegraph_transport_cyclonedds placegraph_cyclonedds_loopback_guard GTest::gmock
  LABELS dds)

# Each case runs Cyclone to Cyclone and across vendors, so these link both adapters.
placegraph_add_test(cyclonedds_transport_test
  SOURCES cyclonedds_transport_test.cc
  LIBS placegraph_transport placegraph_transport_cyclonedds GTest::gmock Threads::Threads
  LABELS dds DOMAIN 150)

placegraph_add_test(cyclonedds_request_reply_test
  SOURCES request_reply_test.cc
  LIBS placegraph_transport GTest::gmock Threads::Threads
  LABELS dds DOMAIN 151)

# Fast DDS 2.9.1's own new/delete size mismatch under the asan preset (see fastdds/CMakeLists.txt).
if(PLACEGRAPH_BUILD_TESTS)
  set_property(TEST cyclonedds_transport_test cyclonedds_request_reply_test
    APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()
