#include "service/mapping/place_segmenter_factory.h"

#include <gtest/gtest.h>

namespace placegraph::mapping {
namespace {

core::Keyframe Keyframe(uint64_t id, double x, uint64_t first_landmark) {
  core::Keyframe k;
  k.map_id = "m";
  k.robot_id = "r";
  k.keyframe_id = id;
  k.pose = core::Pose::Planar(x, 0.0, 0.0);
  for (uint64_t i = 0; i < 20; ++i) k.landmark_ids.push_back(first_landmark + i);
  return k;
}

TEST(CreatePlaceSegmenter, MakesAFreshSt360Segmenter) {
  PlaceSegmenterOptions options;
  ASSERT_TRUE(options.Validate().ok());
  std::unique_ptr<PlaceSegmenterInterface> s = CreatePlaceSegmenter(options);
  ASSERT_NE(s, nullptr);
  EXPECT_TRUE(s->places().empty());
  for (uint64_t i = 0; i < 12; ++i) {
    s->AddKeyframe(Keyframe(i + 1, 0.5 * i, i < 6 ? 1 : 101));
    core::DetectionSet none;
    none.robot_id = "r";
    none.keyframe_id = i + 1;
    s->AddDetections(none);
  }
  s->Flush();
  EXPECT_EQ(s->places().size(), 2u);
  EXPECT_EQ(s->edges().size(), 1u);
  EXPECT_NE(s->PlaceOf({"r", 1}), s->PlaceOf({"r", 12}));
}

TEST(PlaceSegmenterOptions, ValidateNamesTheAlgorithmsBrokenRule) {
  PlaceSegmenterOptions options;
  options.st360.change.change_threshold = 2.0;
  const Status s = options.Validate();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("change_threshold"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace placegraph::mapping
