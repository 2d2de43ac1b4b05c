# The map model and shared value types: no DDS, no SQLite.
placegraph_library(placegraph_core
  SOURCES
    coco_classes.cc
    log.cc
    pose.cc
    service_messages.cc
    status.cc
  PUBLIC_LIBS Eigen3::Eigen)
