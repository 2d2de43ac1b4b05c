# The robot simulator library: generated buildings, loaded maps, landmarks, room semantics,
# tours, and the sensor and SLAM error models behind SimulateRun. No DDS, no SQLite:
# placegraph-sim's main wires it to the transport or to a run file.
placegraph_library(placegraph_sim
  SOURCES
    building_generator.cc
    building_layout.cc
    category_objects.cc
    category_vectors.cc
    run_category_vectors.cc
    corridor_lattice.cc
    edge_block_report.cc
    fleet_simulator.cc
    grey_image.cc
    grid_geometry.cc
    grid_io.cc
    junction_plan_scans.cc
    junction_pose_sampler.cc
    junction_scan_set.cc
    junction_truth.cc
    landmarks.cc
    laser_scanner.cc
    loop_closure_detector.cc
    map_yaml.cc
    object_detector.cc
    occupancy_grid.cc
    path_planner.cc
    prior_corridor_grid.cc
    rng.cc
    sensor_profile.cc
    robot_simulator.cc
    room_category.cc
    room_labels.cc
    room_semantics.cc
    scan_clutter.cc
    scanner_models.cc
    simulation_options.cc
    simulation_run.cc
    slam_error_model.cc
    stamp_lockstep.cc
    tour_planner.cc
    visibility.cc
    wall_distance.cc
    world.cc
  PUBLIC_LIBS placegraph_core
  PRIVATE_LIBS opencv_core opencv_imgcodecs Threads::Threads)

# One test program per component, all labelled "sim".
foreach(component building_generator category_vectors run_category_vectors edge_block_report fleet_simulator grid_io junction_plan_scans junction_pose_sampler junction_scan_set junction_truth laser_scanner
                  loop_closure_detector map_yaml object_detector path_planner prior_corridor_grid room_labels room_semantics scanner_models
                  sensor_profile simulation_run slam_error_model stamp_lockstep visibility world)
  placegraph_add_test(placegraph_sim_${component}_test
    SOURCES ${component}_test.cc
    LIBS placegraph_sim
    LABELS sim)
endforeach()

# placegraph-sim's flags (no DDS either, so they are tested alone).
placegraph_library(placegraph_sim_flags
  SOURCES sim_flags.cc
  PUBLIC_LIBS placegraph_sim placegraph_options)
placegraph_add_test(placegraph_sim_flags_test
  SOURCES sim_flags_test.cc
  LIBS placegraph_sim_flags
  LABELS sim)

add_subdirectory(run_file)

# A simulated run into placegraphd over DDS, robots matched and in step (placegraph-sim, tests).
placegraph_library(placegraph_fleet_publisher
  SOURCES fleet_publisher.cc
  PUBLIC_LIBS placegraph_sim placegraph_client)

# placegraph-sim: the fleet over DDS (one Client per robot), or into a run file.
add_executable(placegraph-sim sim_main.cc)
target_compile_features(placegraph-sim PRIVATE cxx_std_20)
target_link_libraries(placegraph-sim PRIVATE placegraph_sim_flags placegraph_run_file placegraph_fleet_publisher)
