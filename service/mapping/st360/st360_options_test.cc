#include "service/mapping/st360/st360_options.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

TEST(St360Options, DefaultsAreValid) { EXPECT_TRUE(St360Options{}.Validate().ok()); }

TEST(St360Options, NamesTheBrokenRuleAndItsPart) {
  St360Options o;
  o.change.th = 1.0;
  const Status s = o.Validate();
  EXPECT_EQ(s.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(s.message().find("change: th must be in (0, 1)"), std::string::npos) << s.message();
}

TEST(St360Options, RejectsAReferenceSearchNoWiderThanTheTranslation) {
  St360Options o;
  o.scene_reference.search_radius_m = 1.0;
  EXPECT_NE(o.Validate().message().find("scene_reference: search_radius_m"), std::string::npos);
}

TEST(St360Options, RejectsSwitchingOffBothCues) {
  St360Options o;
  o.change.use_objects = false;
  o.change.use_covisibility = false;
  EXPECT_FALSE(o.Validate().ok());
}

TEST(WithAblation, SwitchesOffOnePart) {
  const St360Options base;
  EXPECT_FALSE(WithAblation(base, Ablation::kNoObjects).change.use_objects);
  EXPECT_FALSE(WithAblation(base, Ablation::kNoCovisibility).change.use_covisibility);
  const St360Options no_merge = WithAblation(base, Ablation::kNoMerging);
  EXPECT_FALSE(no_merge.local_consistency.enabled);
  EXPECT_FALSE(no_merge.global_merge.enabled);
  EXPECT_FALSE(no_merge.loop_closure.enabled);
  EXPECT_TRUE(no_merge.change.use_objects);
  for (Ablation a : {Ablation::kNone, Ablation::kNoObjects, Ablation::kNoCovisibility, Ablation::kNoMerging}) {
    EXPECT_TRUE(WithAblation(base, a).Validate().ok());
  }
}

}  // namespace
}  // namespace placegraph::mapping::st360
