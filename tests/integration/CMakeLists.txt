# Integration tests: the real placegraphd process, real DDS participants, the real CLI.
placegraph_add_test(daemon_ingest_test SOURCES daemon_ingest_test.cc
  LIBS placegraph_client placegraph_testing SQLite::SQLite3
  DEPENDS placegraphd placegraph LABELS integration dds DOMAIN 10 TIMEOUT 240)
placegraph_add_test(daemon_crash_test SOURCES daemon_crash_test.cc
  LIBS placegraph_client placegraph_testing SQLite::SQLite3
  DEPENDS placegraphd placegraph LABELS integration dds DOMAIN 20 TIMEOUT 240)
placegraph_add_test(sim_fleet_test SOURCES sim_fleet_test.cc
  LIBS placegraph_testing
  DEPENDS placegraphd placegraph placegraph-sim LABELS integration dds DOMAIN 30 TIMEOUT 240)
# Interop: the daemon, robots and the CLI on different DDS vendors (interop_fleet.h).
placegraph_add_test(interop_fastdds_daemon_test SOURCES interop_fastdds_daemon_test.cc
  LIBS placegraph_client placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds interop DOMAIN 140 TIMEOUT 120)
placegraph_add_test(interop_cyclonedds_daemon_test SOURCES interop_cyclonedds_daemon_test.cc
  LIBS placegraph_client placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds interop DOMAIN 142 TIMEOUT 120)
placegraph_add_test(interop_mixed_fleet_test SOURCES interop_mixed_fleet_test.cc
  LIBS placegraph_client placegraph_testing
  DEPENDS placegraphd placegraph placegraph-sim LABELS integration dds interop DOMAIN 144 TIMEOUT 120)
placegraph_add_test(interop_bounds_test SOURCES interop_bounds_test.cc
  LIBS placegraph_client placegraph_testing
  DEPENDS placegraphd placegraph placegraph-overbound-peer LABELS integration dds interop
  DOMAIN 146 TIMEOUT 120)
# The place commands (places, place, render) on a map two simulated robots made.
placegraph_add_test(cli_places_test SOURCES cli_places_test.cc
  LIBS placegraph_testing opencv_core opencv_imgproc opencv_imgcodecs
  DEPENDS placegraphd placegraph placegraph-sim LABELS integration dds cli DOMAIN 40 TIMEOUT 120)
# render, export and import-grid through placegraph-images: help, usage errors, no OpenCV in placegraph.
placegraph_add_test(cli_image_commands_test SOURCES cli_image_commands_test.cc
  LIBS placegraph_testing placegraph_child_process DEPENDS placegraph placegraph-images LABELS integration cli)
# placegraph export / import: the snapshot round trip through a real daemon, Nav2 GeoJSON, DOT, PNG.
placegraph_add_test(map_export_test SOURCES map_export_test.cc
  LIBS placegraph_testing opencv_core opencv_imgcodecs
  DEPENDS placegraphd placegraph placegraph-sim LABELS integration dds cli DOMAIN 44 TIMEOUT 300)
# The issue's precision/recall floors: placegraphd mapping 3 simulated robots, scored by the eval scorer.
placegraph_add_test(fleet_place_mapping_test SOURCES fleet_place_mapping_test.cc
  LIBS placegraph_eval placegraph_testing
  DEPENDS placegraphd LABELS integration dds eval DOMAIN 70 TIMEOUT 120)
# Place ids stay stable for clients across a daemon restart (the layer is rebuilt from the file).
placegraph_add_test(daemon_restart_places_test SOURCES daemon_restart_places_test.cc
  LIBS placegraph_eval placegraph_testing
  DEPENDS placegraphd LABELS integration dds eval DOMAIN 80 TIMEOUT 120)
# The bad-input corpus: every class of refused sample, on each vendor (raw CDR from placegraph-raw-peer).
placegraph_add_test(bad_input_corpus_test SOURCES bad_input_corpus_test.cc
  LIBS placegraph_client placegraph_testing SQLite::SQLite3
  DEPENDS placegraphd placegraph placegraph-raw-peer LABELS integration dds DOMAIN 148 TIMEOUT 180)
# placegraph-replay-carmen into the real daemon: a piece of the intel log (skipped without ../shared).
placegraph_add_test(carmen_replay_test SOURCES carmen_replay_test.cc
  LIBS placegraph_testing
  DEPENDS placegraphd placegraph placegraph-replay-carmen LABELS integration dds replay DOMAIN 196 TIMEOUT 180)
# The junction-map targets: placegraphd's junctions from 3 simulated robots, scored against the truth.
placegraph_add_test(fleet_junction_map_test SOURCES fleet_junction_map_test.cc
  LIBS placegraph_eval placegraph_testing
  DEPENDS placegraphd placegraph-eval LABELS integration dds eval DOMAIN 198 TIMEOUT 400)
# The junction layer: placegraphd mapping 3 simulated robots' scans with the shipped model, against the
# generated building's true junctions.
placegraph_add_test(fleet_junction_mapping_test SOURCES fleet_junction_mapping_test.cc
  LIBS placegraph_fleet_publisher placegraph_eval placegraph_client placegraph_sim placegraph_mapping placegraph_junction_layer placegraph_junction_classifier
    placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds DOMAIN 90 TIMEOUT 240)

# Edge objects: placegraphd maps 3 simulated robots' detections onto corridor edges; `placegraph
# junctions --objects` lists them near the true objects; a restart rebuilds them.
placegraph_add_test(edge_objects_daemon_test SOURCES edge_objects_daemon_test.cc
  LIBS placegraph_fleet_publisher placegraph_client placegraph_sim placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds DOMAIN 184 TIMEOUT 240)

# Routes: placegraphd on each vendor maps 2 simulated robots in a generated building; `placegraph
# route` between its places, to a category, from a pose, and its errors.
placegraph_add_test(route_daemon_test SOURCES route_daemon_test.cc
  LIBS placegraph_fleet_publisher placegraph_client placegraph_sim placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds DOMAIN 176 TIMEOUT 300)

# Localization: a corridor grid imported as a prior junction layer into placegraphd on each vendor;
# `placegraph localize` finds driven paths top-1, and bad observations and maps get their errors.
placegraph_add_test(localize_daemon_test SOURCES localize_daemon_test.cc
  LIBS placegraph_cli_commands placegraph_client placegraph_sim placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds cli DOMAIN 180 TIMEOUT 180)

# placegraph edge: block via the CLI and routes avoid it, a restart keeps it, a second fleet driving
# it reopens it (map event), a restriction holds for its robot only.
placegraph_add_test(blocked_edges_daemon_test SOURCES blocked_edges_daemon_test.cc
  LIBS placegraph_fleet_publisher placegraph_client placegraph_sim placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds DOMAIN 190 TIMEOUT 300)

# Traversal times: 2 simulated robots time the corridor edges (placegraph edge list), a restart does
# not count them again, `placegraph route --cost time` uses them.
placegraph_add_test(traversal_times_daemon_test SOURCES traversal_times_daemon_test.cc
  LIBS placegraph_fleet_publisher placegraph_client placegraph_sim placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds DOMAIN 224 TIMEOUT 300)

# Robots' edge state reports on each vendor: a prior corridor blocked and opened by a robot (edge
# list, map event, routes), bad reports rejected by reason and counted.
# placegraph-sim --block-edge-after: a simulated robot's edge state report through a real placegraphd.
placegraph_add_test(sim_edge_block_test SOURCES sim_edge_block_test.cc
  LIBS placegraph_sim placegraph_testing
  DEPENDS placegraphd placegraph placegraph-sim LABELS integration dds DOMAIN 103 TIMEOUT 240)
placegraph_add_test(edge_states_daemon_test SOURCES edge_states_daemon_test.cc
  LIBS placegraph_client placegraph_sim placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds DOMAIN 226 TIMEOUT 200)

# placegraph import-grid: the demo's building as a prior junction layer in a real placegraphd.
placegraph_add_test(import_grid_test SOURCES import_grid_test.cc
  LIBS placegraph_sim placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds cli DOMAIN 150 TIMEOUT 120)

# Place categories from robots' classifier vectors through a real placegraphd on both vendors.
placegraph_add_test(category_vectors_daemon_test SOURCES category_vectors_daemon_test.cc
  LIBS placegraph_fleet_publisher placegraph_eval placegraph_sim placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds DOMAIN 220 TIMEOUT 300)

# DDS Security end to end (deploy/security/make-test-pki.sh): authenticated ingest on both vendors
# and across them both ways, no access without a certificate, no robot speaking for the daemon or
# another robot, none for a revoked robot, no plaintext map id on the wire (tcpdump on the
# namespace's lo).
placegraph_add_test(security_test SOURCES security_test.cc
  LIBS placegraph_client placegraph_testing
  DEPENDS placegraphd placegraph LABELS integration dds security DOMAIN 210 TIMEOUT 300)
