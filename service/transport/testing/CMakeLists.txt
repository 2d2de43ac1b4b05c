# The conformance suite of TransportInterface over both vendors, and placegraph-overbound-peer.
if(NOT PLACEGRAPH_BUILD_TESTS)
  return()
endif()

# The suite's two binaries, each run once per vendor pair and once per vendor (its cases named
# ".../FastDdsToCycloneDds", ".../FastDds"), every run in a process and a DDS domain of its own:
# Fast DDS numbers a process's participants on from 0 and finds peers among ids 0..31 only
# (maxInitialPeersRange 32 in deploy/dds/fastdds_loopback.xml), so one process may not hold the
# ~90 participants of the whole suite. Domains 160..171.
set(domain 160)
foreach(suite transport_pub_sub_test transport_request_reply_test)
  string(REPLACE "transport_" "" source ${suite})
  string(REPLACE "_test" "_test.cc" source ${source})
  add_executable(${suite} ${source})
  if(suite STREQUAL "transport_request_reply_test")
    target_sources(${suite} PRIVATE request_reply_fields_test.cc edge_request_reply_test.cc)  # payloads, same fixture
  else()
    target_sources(${suite} PRIVATE one_vendor_test.cc)  # the one-vendor cases, same runs
  endif()
  target_link_libraries(${suite} PRIVATE placegraph_transport GTest::gmock GTest::gtest
    GTest::gtest_main Threads::Threads)
  target_compile_features(${suite} PRIVATE cxx_std_20)
  target_include_directories(${suite} PRIVATE ${PROJECT_SOURCE_DIR})
  foreach(run FastDdsToFastDds CycloneDdsToCycloneDds FastDdsToCycloneDds CycloneDdsToFastDds
              FastDds CycloneDds)
    add_test(NAME ${suite}.${run} COMMAND ${suite} --gtest_filter=*/${run})
    placegraph_set_test_environment(${suite}.${run} ${domain} 300 "dds;interop")
    # Fast DDS 2.9.1 itself deletes its StatisticsReaderImpl through a base of another size;
    # under the asan preset that aborts every test that deletes a reader. Ignore that report.
    set_property(TEST ${suite}.${run} APPEND PROPERTY ENVIRONMENT
      "ASAN_OPTIONS=new_delete_type_mismatch=0")
    math(EXPR domain "${domain} + 1")
  endforeach()
endforeach()

# Both adapters' sample codecs, no DDS entity: what the fuzz targets decode through.
placegraph_add_test(transport_sample_codec_test
  SOURCES sample_codec_test.cc
  LIBS placegraph_transport_fastdds placegraph_transport_cyclonedds
  LABELS unit)

# placegraph-overbound-peer: raw writers of both vendors that break the IDL's bounds, for
# tests/integration/interop_bounds_test.cc. A test peer, not adapter code: the Fast DDS one writes
# through the adapter's ParticipantInterface (which checks no bound), the Cyclone one through the
# raw C API with unbounded twins of the types. Those share the real ones' C symbol names, so this
# program links neither placegraph_idl_cyclonedds nor the Cyclone adapter.
# No type information: with it, Cyclone would compare the unbounded and the real types and refuse
# some matches (detections); without it, it matches on the type name as Fast DDS does.
find_package(CycloneDDS 0.10 REQUIRED)  # imported targets are per directory
idlc_generate(TARGET placegraph_idl_unbounded_sources NO_TYPE_INFO
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/unbounded_placegraph.idl)
get_target_property(PLACEGRAPH_UNBOUNDED_GEN_FILES placegraph_idl_unbounded_sources INTERFACE_SOURCES)

add_executable(placegraph-overbound-peer
  cyclone_overbound_writer.cc
  fastdds_overbound_writer.cc
  overbound_peer_main.cc
  ${PLACEGRAPH_UNBOUNDED_GEN_FILES})
add_dependencies(placegraph-overbound-peer placegraph_idl_unbounded_sources_generate)
# Generated code is not ours to fix; its warnings would drown ours.
set_source_files_properties(${PLACEGRAPH_UNBOUNDED_GEN_FILES} PROPERTIES COMPILE_OPTIONS -w)
target_compile_features(placegraph-overbound-peer PRIVATE cxx_std_20)
target_include_directories(placegraph-overbound-peer PRIVATE ${PROJECT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(placegraph-overbound-peer PRIVATE
  placegraph_cyclonedds_loopback_guard placegraph_transport_fastdds placegraph_options
  CycloneDDS::ddsc)

# placegraph-raw-peer: raw CDR bytes (ids as byte sequences, the tracking enum as a number, a cut
# detection set) through Cyclone's C API, for tests/integration/bad_input_corpus_test.cc. Same
# rules as placegraph-overbound-peer: its twin types share the real ones' C names.
idlc_generate(TARGET placegraph_idl_raw_sources NO_TYPE_INFO
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/raw_placegraph.idl)
get_target_property(PLACEGRAPH_RAW_GEN_FILES placegraph_idl_raw_sources INTERFACE_SOURCES)
add_executable(placegraph-raw-peer raw_peer_main.cc ${PLACEGRAPH_RAW_GEN_FILES})
add_dependencies(placegraph-raw-peer placegraph_idl_raw_sources_generate)
set_source_files_properties(${PLACEGRAPH_RAW_GEN_FILES} PROPERTIES COMPILE_OPTIONS -w)
target_compile_features(placegraph-raw-peer PRIVATE cxx_std_20)
target_include_directories(placegraph-raw-peer PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(placegraph-raw-peer PRIVATE
  placegraph_cyclonedds_loopback_guard placegraph_options CycloneDDS::ddsc)
