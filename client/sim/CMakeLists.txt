# The robot simulator library: generated buildings, loaded maps, landmarks, tours and
# simulated keyframes. No DDS, no SQLite: placegraph-sim's main wires it to the transport.
placegraph_library(placegraph_sim
  SOURCES
    building_generator.cc
    building_layout.cc
    corridor_lattice.cc
    fleet_simulator.cc
    grey_image.cc
    grid_geometry.cc
    grid_io.cc
    landmarks.cc
    map_yaml.cc
    occupancy_grid.cc
    path_planner.cc
    rng.cc
    robot_simulator.cc
    room_labels.cc
    tour_planner.cc
    visibility.cc
    world.cc
  PUBLIC_LIBS placegraph_core
  PRIVATE_LIBS opencv_core opencv_imgcodecs)

# One test program per component, all labelled "sim".
foreach(component building_generator fleet_simulator grid_io map_yaml path_planner room_labels
                  visibility world)
  placegraph_add_test(placegraph_sim_${component}_test
    SOURCES ${component}_test.cc
    LIBS placegraph_sim
    LABELS sim)
endforeach()

# placegraph-sim: the fleet over DDS, one Client per robot.
add_executable(placegraph-sim sim_main.cc)
target_compile_features(placegraph-sim PRIVATE cxx_std_20)
target_link_libraries(placegraph-sim PRIVATE placegraph_sim placegraph_client placegraph_cli_lib)
