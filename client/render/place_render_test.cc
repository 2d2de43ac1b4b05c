#include "client/render/place_render.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "client/render/plain_canvas.h"
#include "client/render/render_test_data.h"
#include "client/sim/sim_test_data.h"

namespace placegraph::render {
namespace {

using testing::IsGrey;

class RenderOnCanvas : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int i = 0; i < 3; ++i) keyframes_.push_back({"robot-1", Eigen::Vector2d(1.0 + i, 1.0), 7});
    for (int i = 0; i < 3; ++i) keyframes_.push_back({"robot-1", Eigen::Vector2d(1.0 + i, 5.0), 9});
    PlainCanvasOptions canvas;
    canvas.resolution = 0.1;
    canvas.margin_m = 1.0;
    auto world = MakePlainCanvas(keyframes_, canvas);
    ASSERT_TRUE(world.ok()) << world.status().ToString();
    world_ = std::move(world).value();
  }

  // The pixel of world point `p` on the canvas (origin (0, 0), 0.1 m cells, 6 m tall).
  cv::Vec3b PixelAt(const cv::Mat& image, const Eigen::Vector2d& p, int scale) const {
    return image.at<cv::Vec3b>(static_cast<int>((6.0 - p.y()) / 0.1 * scale), static_cast<int>(p.x() / 0.1 * scale));
  }

  sim::testing::TempDir dir_;
  sim::World world_;
  std::vector<RenderedKeyframe> keyframes_;
};

TEST_F(RenderOnCanvas, EachPlaceInItsOwnColourOnWhite) {
  const auto png = dir_.path() / "canvas.png";
  RenderOptions options;
  options.pixels_per_cell = 2;
  ASSERT_TRUE(RenderPlaces(world_, keyframes_, {{7, 9}}, {}, png, options).ok());
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(image.cols, 40 * 2);  // 2 m of keyframes + 1 m margin each side, at 0.1 m
  ASSERT_EQ(image.rows, 60 * 2);
  const cv::Vec3b first = PixelAt(image, keyframes_[0].position, 2);
  const cv::Vec3b second = PixelAt(image, keyframes_[3].position, 2);
  EXPECT_FALSE(IsGrey(first));
  EXPECT_FALSE(IsGrey(second));
  EXPECT_NE(first, second);
  EXPECT_EQ(PixelAt(image, {0.3, 3.0}, 2), cv::Vec3b(255, 255, 255));  // no rooms: no grey cells
}

TEST_F(RenderOnCanvas, FlaggedPlaceIdsTurnRed) {
  ASSERT_TRUE(RenderPlaces(world_, keyframes_, {}, {}, dir_.path() / "plain.png", RenderOptions{}).ok());
  ASSERT_TRUE(RenderPlaces(world_, keyframes_, {}, {9}, dir_.path() / "flagged.png", RenderOptions{}).ok());
  const cv::Mat plain = cv::imread((dir_.path() / "plain.png").string(), cv::IMREAD_COLOR);
  const cv::Mat flagged = cv::imread((dir_.path() / "flagged.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(plain.size(), flagged.size());
  // The band of rows around world y, the whole width.
  const auto reddened_around = [&](double y) {
    const int row = static_cast<int>((6.0 - y) / 0.1 * 2);
    return testing::PixelsTurnedRed(plain, flagged, cv::Rect(0, row - 8, plain.cols, 17));
  };
  EXPECT_GT(reddened_around(5.0), 0);  // place 9's label
  EXPECT_EQ(reddened_around(1.0), 0);  // place 7's stays as it was
}

TEST_F(RenderOnCanvas, UnwritablePathIsAnErrorAndWritesNothing) {
  const Status s = RenderPlaces(world_, keyframes_, {}, {}, "/nonexistent/folder/places.png", RenderOptions{});
  EXPECT_EQ(s.code(), ErrorCode::kInternal);
  EXPECT_NE(s.message().find("/nonexistent/folder/places.png"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists("/nonexistent/folder/places.png"));
}

TEST_F(RenderOnCanvas, ScaleOutOfRangeIsRejected) {
  RenderOptions options;
  options.pixels_per_cell = 9;
  EXPECT_EQ(RenderPlaces(world_, keyframes_, {}, {}, dir_.path() / "x.png", options).code(),
            ErrorCode::kInvalidArgument);
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "x.png"));
}

}  // namespace
}  // namespace placegraph::render
