# placegraph-overbound-peer: raw writers of both vendors that break the IDL's bounds, for
# tests/integration/interop_bounds_test.cc. Its unbounded Cyclone types share the real ones' C
# symbol names, so this program links neither placegraph_idl_cyclonedds nor the Cyclone adapter.
if(NOT PLACEGRAPH_BUILD_TESTS)
  return()
endif()

# No type information: with it, Cyclone would compare the unbounded and the real types and refuse
# some matches (detections); without it, it matches on the type name as Fast DDS does.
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
  placegraph_cyclonedds_loopback_guard placegraph_transport_fastdds placegraph_idl_fastdds
  placegraph_options CycloneDDS::ddsc fastrtps)
