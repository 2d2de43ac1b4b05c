# placegraph-train-junctions: the junction SVM (service/mapping/junctions/) trained on labelled
# scans of generated buildings (client/sim/junction_scan_set.h). It writes data/junction_model.yml.gz.
placegraph_library(placegraph_train
  SOURCES
    junction_class_names.cc
    junction_confusion.cc
    junction_training.cc
    path_junction_scans.cc
    scan_classification.cc
  PUBLIC_LIBS placegraph_sim placegraph_junction_classifier placegraph_junction_layer)

add_executable(placegraph-train-junctions train_main.cc)
target_compile_features(placegraph-train-junctions PRIVATE cxx_std_20)
target_link_libraries(placegraph-train-junctions PRIVATE placegraph_train)
target_compile_definitions(placegraph-train-junctions PRIVATE PLACEGRAPH_TRAIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

placegraph_add_test(placegraph_train_junction_training_test
  SOURCES junction_training_test.cc
  LIBS placegraph_train
  LABELS train)
