#include "service/mapping/edge_objects/edge_object_options.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::edge_objects {
namespace {

TEST(EdgeObjectOptions, DefaultsAreValid) { EXPECT_TRUE(EdgeObjectOptions().Validate().ok()); }

TEST(EdgeObjectOptions, AnApertureOfHalfATurnIsRefusedByName) {
  EdgeObjectOptions options;
  options.alpha_deg = 180;
  const Status s = options.Validate();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("alpha_deg"), std::string::npos) << s.message();
}

TEST(EdgeObjectOptions, OneDetectionCannotMakeAnObject) {
  EdgeObjectOptions options;
  options.min_detections = 1;
  EXPECT_NE(options.Validate().message().find("min_detections"), std::string::npos);
}

TEST(EdgeObjectOptions, ANegativeMergeRadiusIsRefused) {
  EdgeObjectOptions options;
  options.merge_radius_m = -1;
  EXPECT_NE(options.Validate().message().find("merge_radius_m"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::mapping::edge_objects
