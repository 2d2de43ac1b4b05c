# The map model and shared value types: no DDS, no SQLite.
placegraph_library(placegraph_core
  SOURCES
    coco_classes.cc
    edge_state.cc
    listed_place_layer.cc
    log.cc
    pose.cc
    service_messages.cc
    status.cc
    utf8.cc
  PUBLIC_LIBS Eigen3::Eigen)

placegraph_add_test(placegraph_core_test SOURCES edge_state_test.cc listed_place_layer_test.cc utf8_test.cc LIBS placegraph_core LABELS unit)
