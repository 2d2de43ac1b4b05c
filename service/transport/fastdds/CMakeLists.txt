# Fast DDS adapter of TransportInterface. Fast DDS and the fastddsgen types stay in this folder:
# both are PRIVATE to placegraph_transport_fastdds.

# C++ types generated from the IDL at build time (never committed). No -typeobject: the type
# objects it adds break discovery with Cyclone DDS.
set(PLACEGRAPH_IDL ${PROJECT_SOURCE_DIR}/idl/placegraph.idl)
set(PLACEGRAPH_FASTDDS_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/fastdds)
set(PLACEGRAPH_FASTDDS_GEN_FILES
  ${PLACEGRAPH_FASTDDS_GEN_DIR}/placegraph.h
  ${PLACEGRAPH_FASTDDS_GEN_DIR}/placegraph.cxx
  ${PLACEGRAPH_FASTDDS_GEN_DIR}/placegraphPubSubTypes.h
  ${PLACEGRAPH_FASTDDS_GEN_DIR}/placegraphPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${PLACEGRAPH_FASTDDS_GEN_FILES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PLACEGRAPH_FASTDDS_GEN_DIR}
  COMMAND ${FASTDDSGEN} -replace -d ${PLACEGRAPH_FASTDDS_GEN_DIR} ${PLACEGRAPH_IDL}
  DEPENDS ${PLACEGRAPH_IDL}
  COMMENT "fastddsgen: generating Fast DDS types from placegraph.idl"
  VERBATIM)

# The generated headers are PUBLIC to this library only; it is linked PRIVATE below, so they are
# not reachable from anything outside the adapter (and its own tests, which link it directly).
add_library(placegraph_idl_fastdds STATIC
  ${PLACEGRAPH_FASTDDS_GEN_DIR}/placegraph.cxx
  ${PLACEGRAPH_FASTDDS_GEN_DIR}/placegraphPubSubTypes.cxx)
target_compile_features(placegraph_idl_fastdds PUBLIC cxx_std_20)
target_include_directories(placegraph_idl_fastdds PUBLIC ${PLACEGRAPH_FASTDDS_GEN_DIR})
target_link_libraries(placegraph_idl_fastdds PUBLIC fastrtps fastcdr)
# Generated code is not ours to fix; its warnings would drown ours.
target_compile_options(placegraph_idl_fastdds PRIVATE -w)

placegraph_library(placegraph_transport_fastdds
  SOURCES
    conversions.cc
    edge_conversions.cc
    endpoint_qos.cc
    loopback_guard.cc
    participant.cc
    query_conversions.cc
    received_sample.cc
    sample_codec.cc
    security_properties.cc
  PUBLIC_LIBS placegraph_transport_api
  PRIVATE_LIBS placegraph_idl_fastdds fastrtps fastcdr Threads::Threads)

placegraph_add_test(fastdds_loopback_guard_test
  SOURCES loopback_guard_test.cc
  LIBS placegraph_transport placegraph_transport_fastdds fastrtps GTest::gmock
  LABELS dds)

# Fast DDS 2.9.1 itself deletes its StatisticsReaderImpl through a base of another size; under the
# asan preset that aborts every test that deletes a reader. Ignore that one report for these tests
# (and every other test that runs Fast DDS: see testing/CMakeLists.txt).
if(PLACEGRAPH_BUILD_TESTS)
  set_property(TEST fastdds_loopback_guard_test
    APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()
