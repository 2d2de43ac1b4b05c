# The `placegraph` command-line tool.
# placegraph_cli_lib: cell format, JSON writer, table printer; no DDS, so it builds and tests alone.
placegraph_library(placegraph_cli_lib
  SOURCES
    cell_format.cc
    json_writer.cc
    table_printer.cc
  PUBLIC_LIBS placegraph_core)

# Observation files (placegraph localize --observation): JSON to a localize request and back; the
# CLI's commands and the observation-file fuzz target link it.
placegraph_library(placegraph_observation_file
  SOURCES observation_file.cc
  PUBLIC_LIBS placegraph_core
  PRIVATE_LIBS placegraph_cli_lib placegraph_json)

# A building's grid to its prior junction layer (the grid fork detector on a ROS map or floor plan).
placegraph_library(placegraph_grid_prior
  SOURCES grid_prior.cc
  PUBLIC_LIBS placegraph_sim placegraph_grid_forks)

# The commands and the runner that drives them through placegraph::Client; no OpenCV.
placegraph_library(placegraph_cli_commands
  SOURCES
    category_list_flags.cc
    command_runner.cc
    config_command.cc
    edge_command.cc
    image_command_stand_ins.cc
    import_command.cc
    junctions_command.cc
    keyframes_command.cc
    localize_command.cc
    map_create_command.cc
    maps_command.cc
    place_command.cc
    place_format.cc
    places_command.cc
    program_beside.cc
    route_command.cc
    status_command.cc
  PUBLIC_LIBS placegraph_cli_lib placegraph_client placegraph_options placegraph_observation_file
  PRIVATE_LIBS placegraph_json placegraph_snapshot placegraph_mapping)

# The commands that read or write images (OpenCV imgcodecs), run by placegraph-images
# (image_commands.h: `placegraph` starts without OpenCV's libraries).
placegraph_library(placegraph_cli_image_commands
  SOURCES
    export_command.cc
    import_grid_command.cc
    map_png.cc
    render_command.cc
  PUBLIC_LIBS placegraph_cli_commands
  PRIVATE_LIBS placegraph_json placegraph_render placegraph_export placegraph_snapshot placegraph_grid_prior)

add_executable(placegraph-images images_main.cc)
target_compile_features(placegraph-images PRIVATE cxx_std_20)
target_link_libraries(placegraph-images PRIVATE placegraph_cli_image_commands)

add_executable(placegraph main.cc)
set_target_properties(placegraph PROPERTIES OUTPUT_NAME placegraph)
target_compile_features(placegraph PRIVATE cxx_std_20)
target_link_libraries(placegraph PRIVATE placegraph_cli_commands)
# `placegraph render|export|import-grid` exec placegraph-images from the same directory.
add_dependencies(placegraph placegraph-images)

placegraph_add_test(placegraph_cli_lib_test
  SOURCES
    cell_format_test.cc
    json_writer_test.cc
    table_printer_test.cc
  LIBS placegraph_cli_lib
  LABELS cli)

placegraph_add_test(placegraph_cli_commands_test
  SOURCES
    category_list_flags_test.cc
    command_runner_test.cc
    config_command_test.cc
    edge_command_test.cc
    junctions_command_test.cc
    keyframes_command_test.cc
    localize_command_test.cc
    map_create_command_test.cc
    maps_command_test.cc
    observation_file_test.cc
    place_format_test.cc
    render_command_test.cc
    route_command_test.cc
    status_command_test.cc
  LIBS placegraph_cli_image_commands opencv_core opencv_imgcodecs
  LABELS cli)
