// What the eval tests share: a small two-room floor plan written to a temporary folder, where the
// real benchmark plans are (../shared/data/floorplans; tests skip without it), the JSON line.
#ifndef PLACEGRAPH_CLIENT_EVAL_EVAL_TEST_DATA_H_
#define PLACEGRAPH_CLIENT_EVAL_EVAL_TEST_DATA_H_

#include <filesystem>
#include <optional>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "client/eval/eval_run.h"
#include "client/sim/sim_test_data.h"
#include "tests/testing/json_value.h"

namespace placegraph::eval::testing {

using sim::testing::FloorPlanDir;
using sim::testing::TempDir;

// 8 m x 4 m at 0.05 m/px: walls around, a wall at x = 4 m with a 1 m door (y 1.5..2.5 m). The
// ground truth paints the door line black, so the rooms are x < 4 m and x > 4 m.
inline PlanFiles WriteTwoRoomPlan(const std::filesystem::path& dir) {
  cv::Mat plan(80, 160, CV_8UC1, cv::Scalar(255));
  cv::rectangle(plan, cv::Rect(0, 0, 160, 80), cv::Scalar(0), 2);
  cv::rectangle(plan, cv::Rect(79, 0, 2, 30), cv::Scalar(0), cv::FILLED);   // image rows 0..29: y 2.5..4 m
  cv::rectangle(plan, cv::Rect(79, 50, 2, 30), cv::Scalar(0), cv::FILLED);  // rows 50..79: y 0..1.5 m
  cv::Mat gt = plan.clone();
  cv::rectangle(gt, cv::Rect(79, 30, 2, 20), cv::Scalar(0), cv::FILLED);
  PlanFiles files{dir / "two_rooms.png", dir / "two_rooms_gt_segmentation.png", 0.05};
  cv::imwrite(files.floorplan.string(), plan);
  cv::imwrite(files.ground_truth.string(), gt);
  return files;
}

// The last line of a command's output, which every placegraph-eval command prints as one JSON
// object; nullopt when it is not JSON.
inline std::optional<placegraph::testing::JsonValue> LastJsonLine(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return placegraph::testing::JsonValue::Parse(text.substr(text.find_last_of('\n') + 1));
}

}  // namespace placegraph::eval::testing

#endif  // PLACEGRAPH_CLIENT_EVAL_EVAL_TEST_DATA_H_
