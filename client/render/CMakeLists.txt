# The place-map renderer: places, keyframes, tracks and edges drawn over a floor plan or a plain
# canvas into a PNG. placegraph-eval and `placegraph render` link it; no DDS.
placegraph_library(placegraph_render
  SOURCES
    live_layer.cc
    place_render.cc
    plain_canvas.cc
  PUBLIC_LIBS placegraph_sim
  PRIVATE_LIBS opencv_core opencv_imgproc opencv_imgcodecs)

placegraph_add_test(placegraph_render_test
  SOURCES
    live_layer_test.cc
    place_render_test.cc
    plain_canvas_test.cc
  LIBS placegraph_render opencv_core opencv_imgcodecs
  LABELS render)
