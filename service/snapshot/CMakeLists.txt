# Map snapshots: the whole place and junction layers of one map as protobuf (snapshot.proto,
# compiled here at build time, never committed). protobuf is PRIVATE: the generated types stay
# behind snapshot_codec.h.
find_package(Protobuf REQUIRED GLOBAL)  # GLOBAL: client/sim/run_file finds the same targets

set(snapshot_generated ${PROJECT_BINARY_DIR}/service/snapshot/snapshot.pb.cc
                       ${PROJECT_BINARY_DIR}/service/snapshot/snapshot.pb.h)
add_custom_command(
  OUTPUT ${snapshot_generated}
  COMMAND protobuf::protoc -I ${PROJECT_SOURCE_DIR} --cpp_out ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/snapshot.proto
  DEPENDS snapshot.proto protobuf::protoc
  COMMENT "protoc service/snapshot/snapshot.proto"
  VERBATIM)
add_library(placegraph_snapshot_proto STATIC ${snapshot_generated})
target_include_directories(placegraph_snapshot_proto PUBLIC ${PROJECT_BINARY_DIR})
target_link_libraries(placegraph_snapshot_proto PUBLIC protobuf::libprotobuf)
target_compile_features(placegraph_snapshot_proto PUBLIC cxx_std_20)

placegraph_library(placegraph_snapshot
  SOURCES
    map_snapshot.cc
    snapshot_check.cc
    snapshot_codec.cc
  PUBLIC_LIBS placegraph_core
  PRIVATE_LIBS placegraph_snapshot_proto)

placegraph_add_test(snapshot_codec_test SOURCES snapshot_codec_test.cc
  LIBS placegraph_snapshot placegraph_testing LABELS unit)
