// What the localization-evaluation tests share: a T of corridors (20 m x 15 m floor plan) with its
// junctions by hand, loaded as a world, and the corridor graph built on it.
#ifndef PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_TEST_DATA_H_
#define PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_TEST_DATA_H_

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "client/eval/true_corridor_graph.h"
#include "client/sim/world.h"

namespace placegraph::eval::testing {

// Node indices of TCorridorJunctions.
inline constexpr size_t kWest = 0, kEast = 1, kNorth = 2, kTee = 3;

// A corridor 2 m wide along y = 5 m from x = 0.5 to 19.5 m, and one 2 m wide up x = 10 m from it
// to y = 14.5 m, at 0.05 m/px; one region, so the whole is one room (label 1).
inline sim::World TCorridorWorld(const std::filesystem::path& dir) {
  const double res = 0.05;
  const int width = 400, height = 300;
  cv::Mat plan(height, width, CV_8UC1, cv::Scalar(0));
  auto rect = [&](double x0, double y0, double x1, double y1) {  // world metres; image rows grow downwards
    cv::rectangle(plan, cv::Point(static_cast<int>(x0 / res), height - static_cast<int>(y1 / res)),
                  cv::Point(static_cast<int>(x1 / res) - 1, height - static_cast<int>(y0 / res) - 1), cv::Scalar(255),
                  cv::FILLED);
  };
  rect(0.5, 4.0, 19.5, 6.0);
  rect(9.0, 6.0, 11.0, 14.5);
  const std::filesystem::path image = dir / "t_corridor.png";
  cv::imwrite(image.string(), plan);
  cv::imwrite((dir / "t_corridor_gt_segmentation.png").string(), plan);
  auto world = sim::LoadFloorPlanWorld(image, sim::LandmarkOptions{}, dir / "t_corridor_gt_segmentation.png", res);
  EXPECT_TRUE(world.ok()) << world.status().ToString();
  return std::move(world).value();
}

inline std::vector<JunctionPoint> TCorridorJunctions() {
  return {{core::JunctionType::kEnd, {1.0, 5.0}},
          {core::JunctionType::kEnd, {19.0, 5.0}},
          {core::JunctionType::kEnd, {10.0, 14.0}},
          {core::JunctionType::kT, {10.0, 5.0}}};
}

// The edge joining nodes a and b, or graph.edges.size().
inline size_t EdgeBetween(const TrueCorridorGraph& graph, size_t a, size_t b) {
  for (size_t e = 0; e < graph.edges.size(); ++e) {
    if (std::minmax(a, b) == std::minmax(graph.edges[e].a, graph.edges[e].b)) return e;
  }
  return graph.edges.size();
}

inline TrueCorridorGraph TCorridorGraph(const sim::World& world) {
  auto graph = BuildTrueCorridorGraph(world, TCorridorJunctions(), {world.labels.LabelAt(Eigen::Vector2d(10, 5))},
                                      TrueCorridorGraphOptions{});
  EXPECT_TRUE(graph.ok()) << graph.status().ToString();
  return std::move(graph).value();
}

}  // namespace placegraph::eval::testing

#endif  // PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_TEST_DATA_H_
