# Place segmentation: the PlaceSegmenterInterface, its factory and 360ST-Mapping (st360/).
# Algorithms only: no DDS, no SQLite, so they run alone in tests and in placegraph-eval.
placegraph_library(placegraph_mapping
  SOURCES
    corridor_place_admission.cc
    place_category_filter.cc
    place_category_guesser.cc
    place_category_layer.cc
    place_segmenter_factory.cc
    place_segmenter_options.cc
    sample_sequencer.cc
    st360/change_log.cc
    st360/change_probability.cc
    st360/class_counts.cc
    st360/covisibility.cc
    st360/covisibility_calibration.cc
    st360/doorway_detector.cc
    st360/doorway_passage.cc
    st360/global_merger.cc
    st360/keyframe_grid.cc
    st360/keyframe_store.cc
    st360/known_place_matcher.cc
    st360/landmark_set.cc
    st360/local_consistency_filter.cc
    st360/loop_closure_correction.cc
    st360/place_affinity.cc
    st360/place_extent_index.cc
    st360/place_graph_builder.cc
    st360/scene_reference_selector.cc
    st360/st360_options.cc
    st360/st360_segmenter.cc
    st360/weighted_hamming_distance.cc
  PUBLIC_LIBS placegraph_core placegraph_options)

# One test program per component, all labelled "mapping".
foreach(component block_grid change_probability class_counts covisibility covisibility_calibration doorway_detector doorway_passage
                  global_merger known_place_matcher landmark_set local_consistency_filter loop_closure_correction place_affinity place_extent_index place_graph_builder
                  scene_reference_selector st360_culling st360_options st360_segmenter
                  weighted_hamming_distance)
  placegraph_add_test(placegraph_mapping_${component}_test
    SOURCES st360/${component}_test.cc
    LIBS placegraph_mapping
    LABELS mapping)
endforeach()
placegraph_add_test(placegraph_mapping_place_category_guesser_test
  SOURCES place_category_guesser_test.cc
  LIBS placegraph_mapping
  LABELS mapping)
placegraph_add_test(placegraph_mapping_place_category_filter_test
  SOURCES place_category_filter_test.cc
  LIBS placegraph_mapping
  LABELS mapping)
placegraph_add_test(placegraph_mapping_place_category_layer_test
  SOURCES place_category_layer_test.cc
  LIBS placegraph_mapping
  LABELS mapping)
placegraph_add_test(placegraph_mapping_sample_sequencer_test
  SOURCES sample_sequencer_test.cc
  LIBS placegraph_mapping
  LABELS mapping)
placegraph_add_test(placegraph_mapping_place_segmenter_factory_test
  SOURCES place_segmenter_factory_test.cc
  LIBS placegraph_mapping
  LABELS mapping)

# The laser junction classifier (junctions/) and the online junction layer built on it.
add_library(placegraph_junction_classifier_interface INTERFACE)
target_include_directories(placegraph_junction_classifier_interface INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(placegraph_junction_classifier_interface INTERFACE placegraph_core)

# The classifier (lidar-signature-node-classification §3.1, §5): scan signature, RBF SVM with
# OpenCV's ml module (private: cv::Exception becomes a Status inside svm_junction_classifier.cc),
# cross-validated C and γ, and the factory the daemon calls.
placegraph_library(placegraph_junction_classifier
  SOURCES
    junctions/junction_classifier_factory.cc
    junctions/scan_signature.cc
    junctions/svm_junction_classifier.cc
    junctions/svm_model_selection.cc
  PUBLIC_LIBS placegraph_junction_classifier_interface placegraph_core
  PRIVATE_LIBS opencv_core opencv_ml)
foreach(component scan_signature svm_junction_classifier svm_model_selection junction_classifier_factory)
  placegraph_add_test(placegraph_mapping_${component}_test
    SOURCES junctions/${component}_test.cc
    LIBS placegraph_junction_classifier
    LABELS mapping)
endforeach()

placegraph_library(placegraph_junction_layer
  SOURCES
    junction_layer/corridor_edges.cc
    junction_layer/junction_clusters.cc
    junction_layer/junction_layer.cc
    junction_layer/junction_layer_options.cc
    junction_layer/observation_placement.cc
    junction_layer/patrol_passes.cc
    junction_layer/straight_motion_gate.cc
  PUBLIC_LIBS placegraph_core placegraph_options placegraph_junction_classifier_interface)
foreach(component corridor_edges junction_clusters junction_layer junction_layer_options observation_placement patrol_passes
                  straight_motion_gate)
  placegraph_add_test(placegraph_junction_layer_${component}_test
    SOURCES junction_layer/${component}_test.cc
    LIBS placegraph_junction_layer
    LABELS mapping)
endforeach()

# Edge objects (topological-localization-edge-weights §3.2, Fig. 4): detections tracked per class,
# triangulated from two or more bearings, placed on corridor edges, refined and faded over passes.
# OpenCV's ml module is private to the SVM association (cv::Exception becomes a Status there).
placegraph_library(placegraph_edge_objects
  SOURCES
    edge_objects/bearing_triangulation.cc
    edge_objects/edge_object_layer.cc
    edge_objects/edge_object_options.cc
    edge_objects/edge_object_placement.cc
    edge_objects/edge_object_store.cc
    edge_objects/gated_bearing_association.cc
    edge_objects/greedy_pairs.cc
    edge_objects/junction_layer_feed.cc
    edge_objects/object_tracker.cc
    edge_objects/svm_track_association.cc
    edge_objects/tracking_vector.cc
  PUBLIC_LIBS placegraph_core placegraph_junction_layer
  PRIVATE_LIBS opencv_core opencv_ml)
foreach(component bearing_triangulation edge_object_layer edge_object_options edge_object_placement edge_object_store
                  gated_bearing_association object_tracker svm_track_association tracking_vector)
  placegraph_add_test(placegraph_edge_objects_${component}_test
    SOURCES edge_objects/${component}_test.cc
    LIBS placegraph_edge_objects
    LABELS mapping)
endforeach()

# Route search over places and junctions (routing/).
add_subdirectory(routing)
# Topological localization on the junction layer (localization/): the edge-weight function W.
add_subdirectory(localization)
# Forks from an occupancy grid (semantic-fork-topology): the offline prior junction layer.
placegraph_library(placegraph_grid_forks
  SOURCES
    grid_forks/corridor_links.cc
    grid_forks/corridor_regions.cc
    grid_forks/fork_detector.cc
    grid_forks/fork_merge.cc
    grid_forks/free_space_grid.cc
    grid_forks/grid_fork_options.cc
    grid_forks/prior_matching.cc
    grid_forks/road_scan.cc
    grid_forks/wall_clearance.cc
  PUBLIC_LIBS placegraph_core
  PRIVATE_LIBS opencv_core opencv_imgproc)
foreach(component corridor_regions fork_detector fork_merge prior_matching road_scan)
  placegraph_add_test(placegraph_grid_forks_${component}_test
    SOURCES grid_forks/${component}_test.cc
    LIBS placegraph_grid_forks
    LABELS mapping)
endforeach()
