# placegraph-bench-junctions: per-scan cost of the junction classifier (signature + SVM) against
# OpenCV's raw SVM predict, next to the scan budget of 3 robots at 10 Hz.
add_executable(placegraph-bench-junctions main.cc)
target_compile_features(placegraph-bench-junctions PRIVATE cxx_std_20)
target_compile_definitions(placegraph-bench-junctions PRIVATE PLACEGRAPH_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(placegraph-bench-junctions PRIVATE
  placegraph_bench_common placegraph_junction_classifier placegraph_sim opencv_core opencv_ml)
