# placegraph-eval: scores place segmentation against ground-truth rooms (360ST-Mapping Table I) on
# simulated runs, in-process or through a real placegraphd, and on maps a running daemon keeps.
# It starts placegraphd as a child the way the benchmarks do (placegraph_child_process, client/process).

placegraph_library(placegraph_eval
  SOURCES
    all_command.cc
    categories_command.cc
    categories_via_daemon.cc
    category_scorer.cc
    corridor_walk.cc
    daemon_junction_reader.cc
    daemon_map_reader.cc
    default_segmenter.cc
    daemon_mapping.cc
    edge_object_evaluation.cc
    edge_object_scorer.cc
    edge_objects_command.cc
    eval_run.cc
    fleet_layer.cc
    fleet_command.cc
    import_grid_command.cc
    junction_bin_sweep.cc
    junction_evaluation.cc
    junction_map_evaluation.cc
    junction_map_in_process.cc
    junction_map_scorer.cc
    junction_plan_sets.cc
    junction_scan_render.cc
    junctions_command.cc
    layer_routes.cc
    localize_command.cc
    localization_evaluation.cc
    localization_layer.cc
    localization_report.cc
    localization_sequence.cc
    map_path_truth.cc
    path_localizer_factory.cc
    mapped_run.cc
    offline_mapping.cc
    paired_difference.cc
    place_evaluation.cc
    place_render.cc
    place_scorer.cc
    places_command.cc
    plan_folder.cc
    plan_split.cc
    pose_truth.cc
    route_localization.cc
    route_localization_report.cc
    routes_command.cc
    run_file_replay.cc
    run_flags.cc
    scans_command.cc
    segment_objects.cc
    score_command.cc
    score_summary.cc
    score_table.cc
    true_corridor_graph.cc
    true_junctions.cc
  PUBLIC_LIBS placegraph_sim placegraph_fleet_publisher placegraph_render placegraph_client placegraph_cli_lib placegraph_options placegraph_mapping
    placegraph_train placegraph_grid_prior placegraph_edge_objects placegraph_localization placegraph_routing
  PRIVATE_LIBS placegraph_child_process placegraph_run_file placegraph_snapshot opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(placegraph_eval PRIVATE
  PLACEGRAPH_LOOPBACK_PROFILE="${PROJECT_SOURCE_DIR}/deploy/dds/fastdds_loopback.xml"
  PLACEGRAPH_EVAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(placegraph-eval main.cc)
target_compile_features(placegraph-eval PRIVATE cxx_std_20)
target_link_libraries(placegraph-eval PRIVATE placegraph_eval)

# Unit tests, one program per component, all labelled "eval".
foreach(component category_scorer edge_object_scorer paired_difference place_scorer score_summary plan_folder plan_split pose_truth place_render
                  junction_map_scorer true_junctions true_corridor_graph corridor_walk localization_sequence layer_routes)
  placegraph_add_test(placegraph_eval_${component}_test
    SOURCES ${component}_test.cc
    LIBS placegraph_eval placegraph_testing opencv_core opencv_imgproc opencv_imgcodecs
    LABELS eval)
endforeach()

placegraph_add_test(placegraph_eval_junctions_command_test
  SOURCES junctions_command_test.cc
  LIBS placegraph_eval placegraph_testing opencv_core opencv_imgproc opencv_imgcodecs
  LABELS eval)

placegraph_add_test(placegraph_eval_places_command_test
  SOURCES places_command_test.cc
  LIBS placegraph_eval placegraph_testing opencv_core opencv_imgproc opencv_imgcodecs
  LABELS eval)

# Starts a real placegraphd on domain 187.
placegraph_add_test(placegraph_eval_localize_command_test
  SOURCES localize_command_test.cc
  LIBS placegraph_eval placegraph_testing opencv_core opencv_imgproc opencv_imgcodecs
  DEPENDS placegraphd
  LABELS eval dds DOMAIN 187 TIMEOUT 120)

# Starts real placegraphd processes on domains 60..63.
placegraph_add_test(placegraph_eval_daemon_mapping_test
  SOURCES daemon_mapping_test.cc
  LIBS placegraph_eval placegraph_run_file placegraph_testing opencv_core opencv_imgproc opencv_imgcodecs
  DEPENDS placegraphd placegraph
  LABELS eval dds DOMAIN 60 TIMEOUT 240)

# Starts a real placegraphd on domain 100.
placegraph_add_test(placegraph_eval_routes_command_test
  SOURCES routes_command_test.cc
  LIBS placegraph_eval placegraph_testing opencv_core opencv_imgproc opencv_imgcodecs
  DEPENDS placegraphd
  LABELS eval dds DOMAIN 100 TIMEOUT 240)
