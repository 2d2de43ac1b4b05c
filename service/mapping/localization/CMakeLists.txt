# Topological localization on the junction layer (topological-localization-edge-weights §3.3):
# the evaluation function W, one file per formula, and the best-first path search with its
# exhaustive reference. Algorithms only: no DDS, no SQLite.
placegraph_library(placegraph_localization
  SOURCES
    edge_localizability.cc
    separation_update.cc
    edge_type_factor.cc
    edge_weight.cc
    localization_map.cc
    localize_request_validation.cc
    node_type_factor.cc
    object_class_factor.cc
    object_correspondence.cc
    observation_noise.cc
    observed_path.cc
    path_enumerator.cc
    path_localizer.cc
    path_localizer_options.cc
    path_observation.cc
    path_search.cc
    path_weight_detected_first_node.cc
    path_weight_missed_first_node.cc
    ranked_paths.cc
    robot_position.cc
    step_evaluation.cc
  PUBLIC_LIBS placegraph_core)

foreach(component edge_localizability separation_update edge_type_factor edge_weight localization_map localize_request_validation node_type_factor
                  object_class_factor object_correspondence observation_noise path_localizer path_localizer_options path_observation path_search
                  path_weight_detected_first_node path_weight_missed_first_node ranked_paths robot_position
                  step_evaluation)
  placegraph_add_test(placegraph_localization_${component}_test
    SOURCES ${component}_test.cc
    LIBS placegraph_localization
    LABELS mapping)
endforeach()
