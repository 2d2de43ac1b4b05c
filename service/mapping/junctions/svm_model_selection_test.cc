#include "service/mapping/junctions/svm_model_selection.h"

#include <gtest/gtest.h>

#include "service/mapping/junctions/svm_signatures_test_data.h"

namespace placegraph::mapping::junctions {
namespace {

TEST(SelectSvmParameters, TriesEveryGridPointAndKeepsTheBest) {
  SvmModelSelectionOptions options;
  options.c_grid = {1.0, 5.0};
  options.gamma_grid = {0.1, 1.0, 10.0};
  ScanSignatureOptions signature;
  signature.num_bins = 20;
  Result<ModelSelection> m = SelectSvmParameters(testing::TypeSignatures(10, 20, 1), signature, options);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  ASSERT_EQ(m->grid.size(), 6u);
  EXPECT_EQ(m->grid[1].parameters.c, 1.0);  // C-major
  EXPECT_EQ(m->grid[1].parameters.gamma, 1.0);
  EXPECT_EQ(m->grid[3].parameters.c, 5.0);
  // The best is the first grid point of the highest accuracy.
  size_t best = 0;
  for (size_t i = 1; i < m->grid.size(); ++i) {
    if (m->grid[i].accuracy > m->grid[best].accuracy) best = i;
  }
  EXPECT_EQ(m->best.c, m->grid[best].parameters.c);
  EXPECT_EQ(m->best.gamma, m->grid[best].parameters.gamma);
  EXPECT_DOUBLE_EQ(m->best_accuracy, m->grid[best].accuracy);
  EXPECT_GT(m->best_accuracy, 0.95);
}

TEST(SelectSvmParameters, AClassSmallerThanTheFoldsIsInvalidArgument) {
  ScanSignatureOptions signature;
  signature.num_bins = 20;
  Result<ModelSelection> m = SelectSvmParameters(testing::TypeSignatures(4, 20, 1), signature, {});
  EXPECT_EQ(m.status().code(), ErrorCode::kInvalidArgument);
}

TEST(SvmModelSelectionOptions, ValidateNamesTheBrokenRule) {
  SvmModelSelectionOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.folds = 1;
  EXPECT_NE(o.Validate().message().find("folds"), std::string::npos);
  o = {};
  o.gamma_grid = {};
  EXPECT_NE(o.Validate().message().find("gamma_grid"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::mapping::junctions
