#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "client/cli/command_interface.h"
#include "client/cli/printed_reply.h"
#include "client/render/live_layer.h"

namespace placegraph::cli {
namespace {

namespace fs = std::filesystem;

class RenderCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "placegraph-render-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    // Two places of three keyframes each, 4 m apart, one robot.
    for (uint64_t i = 1; i <= 6; ++i) {
      core::KeyframeInfo k;
      k.robot_id = "robot-1";
      k.keyframe_id = i;
      k.pose = core::Pose::Planar(i <= 3 ? 1.0 + 0.2 * i : 5.0 + 0.2 * i, 2.0, 0.0);
      k.place_id = i <= 3 ? 1 : 2;
      reply_.places.keyframes.push_back(k);
    }
    reply_.places.places.resize(2);
    reply_.places.places[0].place_id = 1;
    reply_.places.places[0].neighbours = {2};
    reply_.places.places[1].place_id = 2;
  }
  void TearDown() override { fs::remove_all(dir_); }

  Status CheckArguments(const std::vector<std::string>& args) const {
    return command_->CheckArguments(ParsedFlags(*command_, args));
  }
  Status WriteFiles(const std::vector<std::string>& args) const {
    return Typed<render::MapLayers>(*command_).WriteFiles(reply_, ParsedFlags(*command_, args));
  }
  std::string Png(const std::string& name) const { return (dir_ / name).string(); }

  std::unique_ptr<CommandInterface> command_ = CreateRenderCommand();
  fs::path dir_;
  render::MapLayers reply_;
};

TEST_F(RenderCommandTest, MapAndPngAreRequired) {
  EXPECT_NE(CheckArguments({"--png", Png("a.png")}).message().find("--map"), std::string::npos);
  EXPECT_NE(CheckArguments({"--map", "lab"}).message().find("--png"), std::string::npos);
  EXPECT_TRUE(CheckArguments({"--map", "lab", "--png", Png("a.png")}).ok());
}

TEST_F(RenderCommandTest, BadPathsAndResolutionAreUsageErrors) {
  EXPECT_NE(CheckArguments({"--map", "lab", "--png", Png("no/such/folder/a.png")}).message().find("no folder"),
            std::string::npos);
  EXPECT_NE(CheckArguments({"--map", "lab", "--png", Png("a.jpg")}).message().find(".png"), std::string::npos);
  EXPECT_NE(CheckArguments({"--map", "lab", "--png", Png("a.png"), "--floorplan", Png("missing.png")})
                .message()
                .find("missing.png"),
            std::string::npos);
  EXPECT_NE(CheckArguments({"--map", "lab", "--png", Png("a.png"), "--resolution", "0"}).message().find("--resolution"),
            std::string::npos);
}

TEST_F(RenderCommandTest, WithoutAPlanTheCanvasSpansTheKeyframes) {
  ASSERT_TRUE(WriteFiles({"--map", "lab", "--png", Png("map.png"), "--resolution", "0.1", "--scale", "1"}).ok());
  const cv::Mat image = cv::imread(Png("map.png"), cv::IMREAD_COLOR);
  // Keyframes span x 1.2..6.2 m, y 2 m; a 2 m margin each side at 0.1 m per cell.
  EXPECT_EQ(image.cols, 90);
  EXPECT_EQ(image.rows, 40);
}

TEST_F(RenderCommandTest, OverAPlanTheImageIsThePlanScaled) {
  cv::Mat plan(80, 160, CV_8UC1, cv::Scalar(255));
  plan.row(0).setTo(0);  // a wall along the top
  ASSERT_TRUE(cv::imwrite(Png("plan.png"), plan));
  ASSERT_TRUE(WriteFiles({"--map", "lab", "--png", Png("map.png"), "--floorplan", Png("plan.png"), "--scale", "3"}).ok());
  const cv::Mat image = cv::imread(Png("map.png"), cv::IMREAD_COLOR);
  EXPECT_EQ(image.cols, 160 * 3);
  EXPECT_EQ(image.rows, 80 * 3);
}

TEST_F(RenderCommandTest, AMapYamlPlacesTheKeyframesByItsResolutionAndOrigin) {
  // 0.1 m pixels, the lower-left pixel at (-2, -1): the keyframes at x 1.2 .. 6.2, y 2 fall
  // 3 m up from the bottom row and 32 .. 82 pixels from the left.
  cv::Mat plan(60, 100, CV_8UC1, cv::Scalar(254));
  ASSERT_TRUE(cv::imwrite(Png("floor.pgm"), plan));
  std::ofstream(Png("floor.yaml")) << "image: floor.pgm\nresolution: 0.1\norigin: [-2.0, -1.0, 0.0]\n"
                                      "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  ASSERT_TRUE(WriteFiles({"--map", "lab", "--png", Png("map.png"), "--floorplan", Png("floor.yaml"), "--scale", "2",
                          "--resolution", "0.05"}).ok());
  const cv::Mat image = cv::imread(Png("map.png"), cv::IMREAD_COLOR);
  ASSERT_EQ(image.cols, 100 * 2) << "the YAML's image, not --resolution, sets the size";
  ASSERT_EQ(image.rows, 60 * 2);
  // The first keyframe at (1.4, 2.0): pixel column 34, row 60 - 1 - 30 from the top.
  const cv::Vec3b dot = image.at<cv::Vec3b>((60 - 1 - 30) * 2 + 1, 34 * 2 + 1);
  const cv::Vec3b empty = image.at<cv::Vec3b>(5, 5);
  EXPECT_NE(dot, empty) << "a keyframe is drawn where the YAML's origin puts it";
}

TEST_F(RenderCommandTest, APlanThatIsNoImageFailsAndWritesNothing) {
  std::ofstream(Png("plan.png")) << "not a png";
  const Status s = WriteFiles({"--map", "lab", "--png", Png("map.png"), "--floorplan", Png("plan.png")});
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("plan.png"), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(Png("map.png")));
}

TEST_F(RenderCommandTest, PrintsWhatItWrote) {
  EXPECT_EQ(PrintedReply(*command_, reply_, {"--map", "lab", "--png", "out.png"}),
            "wrote out.png: map lab, 2 places, 6 keyframes, 0 junctions, on a plain canvas\n");
  EXPECT_EQ(PrintedReply(*command_, reply_, {"--map", "lab", "--png", "out.png", "--json"}),
            R"({"map_id":"lab","png":"out.png","floorplan":"","places":2,"keyframes":6,"junctions":0,"corridor_edges":0})"
            "\n");
}

TEST_F(RenderCommandTest, JunctionsAndCorridorEdgesAreDrawnOverThePlaces) {
  ASSERT_TRUE(WriteFiles({"--map", "lab", "--png", Png("plain.png"), "--resolution", "0.1", "--scale", "2"}).ok());
  reply_.junctions.junctions = {{1, core::JunctionType::kT, 2.0, 2.0, 5, 1}, {2, core::JunctionType::kEnd, 5.0, 2.0, 3, 2}};
  reply_.junctions.edges = {{(uint64_t{1} << 48) + 1, 1, 2, 3.0, 0.0, 1}};
  ASSERT_TRUE(WriteFiles({"--map", "lab", "--png", Png("junctions.png"), "--resolution", "0.1", "--scale", "2"}).ok());
  const cv::Mat plain = cv::imread(Png("plain.png"), cv::IMREAD_COLOR);
  const cv::Mat drawn = cv::imread(Png("junctions.png"), cv::IMREAD_COLOR);
  ASSERT_EQ(plain.size(), drawn.size());
  // Midway along the corridor edge (3.5, 2.0): 5.5 m from the canvas's left edge at x = -0.8 ... the
  // canvas starts 2 m left of the first keyframe (1.2 m), so x = 3.5 is column (3.5 + 0.8) / 0.1 * 2.
  const cv::Vec3b mid = drawn.at<cv::Vec3b>(drawn.rows / 2, static_cast<int>((3.5 + 0.8) / 0.1 * 2));
  EXPECT_EQ(mid, cv::Vec3b(0, 140, 255)) << "the corridor edge is orange";
  EXPECT_GT(cv::norm(plain, drawn, cv::NORM_L1), 0.0);
  EXPECT_EQ(PrintedReply(*command_, reply_, {"--map", "lab", "--png", "out.png", "--json"}),
            R"({"map_id":"lab","png":"out.png","floorplan":"","places":2,"keyframes":6,"junctions":2,"corridor_edges":1})"
            "\n");
}

}  // namespace
}  // namespace placegraph::cli
