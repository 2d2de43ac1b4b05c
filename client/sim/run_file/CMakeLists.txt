# Run files: a simulated run as protobuf messages, generated at build time (never committed), and
# the small reader/writer library placegraph-sim and the evaluation tools link.
find_package(Protobuf REQUIRED GLOBAL)  # GLOBAL: consumers of the static libraries in other folders see protobuf::libprotobuf

# protoc runs from the repository root so the generated header is "client/sim/run_file/run_file.pb.h".
set(run_file_generated ${PROJECT_BINARY_DIR}/client/sim/run_file/run_file.pb.cc
                       ${PROJECT_BINARY_DIR}/client/sim/run_file/run_file.pb.h)
add_custom_command(
  OUTPUT ${run_file_generated}
  COMMAND protobuf::protoc -I ${PROJECT_SOURCE_DIR} --cpp_out ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/run_file.proto
  DEPENDS run_file.proto protobuf::protoc
  COMMENT "protoc client/sim/run_file/run_file.proto"
  VERBATIM)
add_library(placegraph_run_file_proto STATIC ${run_file_generated})
target_include_directories(placegraph_run_file_proto PUBLIC ${PROJECT_BINARY_DIR})
target_link_libraries(placegraph_run_file_proto PUBLIC protobuf::libprotobuf)
target_compile_features(placegraph_run_file_proto PUBLIC cxx_std_20)

# The generated types stay behind run_file.h: protobuf is PRIVATE to this library.
placegraph_library(placegraph_run_file
  SOURCES
    run_file.cc
    run_file_messages.cc
    run_file_truth.cc
  PUBLIC_LIBS placegraph_sim
  PRIVATE_LIBS placegraph_run_file_proto)

placegraph_add_test(placegraph_sim_run_file_test
  SOURCES run_file_test.cc
  LIBS placegraph_run_file
  LABELS sim)
