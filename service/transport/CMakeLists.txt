# The vendor-neutral transport: TransportInterface and DdsTransport, the wire bounds, QoS policy,
# reply cache and service client. The adapters in fastdds/ and cyclonedds/ implement only
# ParticipantInterface (field copies and entities); their vendor libraries stay PRIVATE to them.
placegraph_library(placegraph_transport_api
  SOURCES
    dds_transport.cc
    endpoint_qos.cc
    robot_identity.cc
    security_options.cc
    service_client.cc
    transport_interface.cc
    wire_bounds.cc
    writer_directory.cc
    writer_partitions.cc
  PUBLIC_LIBS placegraph_core Threads::Threads
  PRIVATE_LIBS OpenSSL::Crypto)

add_subdirectory(fastdds)
add_subdirectory(cyclonedds)

# CreateTransport(), CreateParticipant(), CheckLoopbackConfinement(): pick the adapter at run time.
placegraph_library(placegraph_transport
  SOURCES create_transport.cc
  PUBLIC_LIBS placegraph_transport_api
  PRIVATE_LIBS placegraph_transport_fastdds placegraph_transport_cyclonedds)

placegraph_add_test(wire_bounds_test
  SOURCES wire_bounds_test.cc
  LIBS placegraph_transport_api GTest::gmock)

placegraph_add_test(robot_identity_test
  SOURCES robot_identity_test.cc
  LIBS placegraph_transport_api)

placegraph_add_test(security_options_test
  SOURCES security_options_test.cc
  LIBS placegraph_transport_api)

placegraph_add_test(writer_partitions_test
  SOURCES writer_partitions_test.cc
  LIBS placegraph_transport_api)

placegraph_add_test(service_client_test
  SOURCES service_client_test.cc
  LIBS placegraph_transport_api)

placegraph_add_test(writer_directory_test
  SOURCES writer_directory_test.cc
  LIBS placegraph_transport_api)

placegraph_add_test(create_transport_test
  SOURCES create_transport_test.cc
  LIBS placegraph_transport
  LABELS dds)
# See fastdds/CMakeLists.txt: Fast DDS's own new/delete size mismatch under the asan preset.
if(PLACEGRAPH_BUILD_TESTS)
  set_property(TEST create_transport_test APPEND PROPERTY ENVIRONMENT
    "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()

add_subdirectory(testing)
