// What the renderer's tests (here and in client/eval) share: reading colours off drawn PNGs.
// Header-only; the tests link OpenCV themselves.
#ifndef PLACEGRAPH_CLIENT_RENDER_RENDER_TEST_DATA_H_
#define PLACEGRAPH_CLIENT_RENDER_RENDER_TEST_DATA_H_

#include <opencv2/core.hpp>

namespace placegraph::render::testing {

inline bool IsGrey(const cv::Vec3b& c) { return c[0] == c[1] && c[1] == c[2]; }
// The red of a flagged place id (BGR 0, 0, 220), antialiased edges included.
inline bool IsRed(const cv::Vec3b& c) { return c[2] > 150 && c[0] < 80 && c[1] < 80; }

// Pixels of `region` red in `after` but not in `before` (two drawings of the same size).
inline int PixelsTurnedRed(const cv::Mat& before, const cv::Mat& after, const cv::Rect& region) {
  int n = 0;
  for (int r = region.y; r < region.y + region.height; ++r) {
    for (int c = region.x; c < region.x + region.width; ++c) {
      n += !IsRed(before.at<cv::Vec3b>(r, c)) && IsRed(after.at<cv::Vec3b>(r, c));
    }
  }
  return n;
}

}  // namespace placegraph::render::testing

#endif  // PLACEGRAPH_CLIENT_RENDER_RENDER_TEST_DATA_H_
