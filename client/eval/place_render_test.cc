#include "client/eval/place_render.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "client/eval/eval_test_data.h"
#include "client/render/render_test_data.h"

namespace placegraph::eval {
namespace {

class RenderPlacesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto world = LoadPlanWorld(testing::WriteTwoRoomPlan(dir_.path()), 1);
    ASSERT_TRUE(world.ok()) << world.status().ToString();
    world_ = std::move(world).value();
    for (int i = 0; i < 3; ++i) keyframes_.push_back({"robot-1", Eigen::Vector2d(1.0 + i, 1.0), 1});
    for (int i = 0; i < 3; ++i) keyframes_.push_back({"robot-1", Eigen::Vector2d(5.0 + i, 3.0), 2});
    keyframes_.push_back({"robot-2", Eigen::Vector2d(6.0, 1.0), 0});
  }

  cv::Vec3b PixelAt(const cv::Mat& image, const Eigen::Vector2d& p, int scale) const {
    return image.at<cv::Vec3b>(static_cast<int>((4.0 - p.y()) / 0.05 * scale),
                               static_cast<int>(p.x() / 0.05 * scale));
  }

  testing::TempDir dir_;
  sim::World world_;
  std::vector<RenderedKeyframe> keyframes_;
};

const std::vector<NodeVerdict> kNoVerdicts;

using render::testing::IsGrey;

TEST_F(RenderPlacesTest, FalsePositiveIdsAreDrawnRedTruePositivesNot) {
  const auto plain = dir_.path() / "plain.png", judged = dir_.path() / "judged.png";
  ASSERT_TRUE(RenderPlaces(world_, keyframes_, {}, kNoVerdicts, plain, RenderOptions{}).ok());
  const std::vector<NodeVerdict> verdicts = {{.place_id = 1, .room = 1, .true_positive = true},
                                             {.place_id = 2, .room = 1, .true_positive = false}};
  ASSERT_TRUE(RenderPlaces(world_, keyframes_, {}, verdicts, judged, RenderOptions{}).ok());
  const cv::Mat a = cv::imread(plain.string(), cv::IMREAD_COLOR), b = cv::imread(judged.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(a.size(), b.size());
  // Left of the middle wall is place 1, right of it place 2.
  const int left = render::testing::PixelsTurnedRed(a, b, cv::Rect(0, 0, a.cols / 2, a.rows));
  const int right = render::testing::PixelsTurnedRed(a, b, cv::Rect(a.cols / 2, 0, a.cols - a.cols / 2, a.rows));
  EXPECT_EQ(left, 0);
  EXPECT_GT(right, 0);
}

TEST_F(RenderPlacesTest, EachPlaceInItsOwnColourOverThePlan) {
  const auto png = dir_.path() / "places.png";
  RenderOptions options;
  options.pixels_per_cell = 3;
  ASSERT_TRUE(RenderPlaces(world_, keyframes_, {{1, 2}}, kNoVerdicts, png, options).ok());
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(image.cols, 160 * 3);
  ASSERT_EQ(image.rows, 80 * 3);
  // A keyframe of each place away from its id label: coloured, and not the same colour.
  const cv::Vec3b first = PixelAt(image, keyframes_[0].position, 3);
  const cv::Vec3b second = PixelAt(image, keyframes_[5].position, 3);
  EXPECT_FALSE(IsGrey(first));
  EXPECT_FALSE(IsGrey(second));
  EXPECT_NE(first, second);
  // A wall stays dark, an empty corner of a room stays white.
  EXPECT_LT(PixelAt(image, {4.0, 0.5}, 3)[0], 80);
  EXPECT_EQ(PixelAt(image, {0.5, 3.5}, 3), cv::Vec3b(255, 255, 255));
}

TEST_F(RenderPlacesTest, UnwritablePathIsAnError) {
  const Status s = RenderPlaces(world_, keyframes_, {}, kNoVerdicts, "/nonexistent/folder/places.png", RenderOptions{});
  EXPECT_EQ(s.code(), ErrorCode::kInternal);
  EXPECT_NE(s.message().find("/nonexistent/folder/places.png"), std::string::npos);
}

TEST_F(RenderPlacesTest, ScaleOutOfRangeIsRejected) {
  RenderOptions options;
  options.pixels_per_cell = 0;
  EXPECT_EQ(RenderPlaces(world_, keyframes_, {}, kNoVerdicts, dir_.path() / "x.png", options).code(),
            ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace placegraph::eval
