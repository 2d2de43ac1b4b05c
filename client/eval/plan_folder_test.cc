#include "client/eval/plan_folder.h"

#include <fstream>

#include <gtest/gtest.h>

#include "client/eval/eval_test_data.h"

namespace placegraph::eval {
namespace {

void Touch(const std::filesystem::path& path) { std::ofstream(path) << "x"; }

TEST(ListPlans, PlansAreImagesWithGroundTruthBesideThemByName) {
  testing::TempDir dir;
  for (const char* name : {"office_b.png", "office_b_gt_segmentation.png", "office_b_furnitures.png", "lab.png",
                           "lab_gt_segmentation.png", "no_truth.png", "notes.txt"}) {
    Touch(dir.path() / name);
  }
  auto plans = ListPlans(dir.path(), 0.1);
  ASSERT_TRUE(plans.ok()) << plans.status().ToString();
  ASSERT_EQ(plans->size(), 2u);
  EXPECT_EQ((*plans)[0].floorplan.filename(), "lab.png");
  EXPECT_EQ((*plans)[0].ground_truth.filename(), "lab_gt_segmentation.png");
  EXPECT_EQ((*plans)[1].floorplan.filename(), "office_b.png");
  EXPECT_DOUBLE_EQ((*plans)[1].resolution, 0.1);
}

TEST(ListPlans, MissingFolderIsNotFound) {
  auto plans = ListPlans("/nonexistent/placegraph/floorplans", 0.05);
  ASSERT_FALSE(plans.ok());
  EXPECT_EQ(plans.status().code(), ErrorCode::kNotFound);
  EXPECT_NE(plans.status().message().find("/nonexistent/placegraph/floorplans"), std::string::npos);
}

TEST(ListPlans, EveryBenchmarkPlanIsFound) {
  auto dir = testing::FloorPlanDir();
  if (!dir) GTEST_SKIP() << "../shared/data/floorplans not found (set PLACEGRAPH_SHARED_DIR)";
  auto plans = ListPlans(*dir, 0.05);
  ASSERT_TRUE(plans.ok());
  EXPECT_EQ(plans->size(), 13u);  // the table in ../shared/data/README.md
}

}  // namespace
}  // namespace placegraph::eval
