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
  EXPECT_NE(s.message().find("change.th must be in (0, 1)"), std::string::npos) << s.message();
}

TEST(St360Options, RejectsAReferenceSearchNoWiderThanTheTranslation) {
  St360Options o;
  o.scene_reference.search_radius_m = 1.0;
  EXPECT_NE(o.Validate().message().find("scene_reference.search_radius_m"), std::string::npos);
}

TEST(St360Options, PaperIsThePaperAsWritten) {
  const St360Options paper = St360Options::Paper();
  EXPECT_TRUE(paper.Validate().ok());
  EXPECT_EQ(paper.scene_reference.min_translation_m, 1.0) << "Algorithm 1: D > 1";
  EXPECT_EQ(paper.change.change_threshold, 0.5) << "Eq. 6";
  EXPECT_EQ(paper.global_merge.affinity_threshold, 0.0);
  EXPECT_EQ(paper.global_merge.hub_affinity_threshold, 0.0);
  EXPECT_EQ(paper.global_merge.min_affinity_to_within, 0.0);
  EXPECT_EQ(paper.global_merge.network_min_keyframes, 0);
  EXPECT_EQ(paper.global_merge.network_joiner_min_keyframes, 0);
  EXPECT_FALSE(paper.doorway.enabled) << "the paper reads no scans";
}

TEST(St360Options, RejectsABrokenHubRule) {
  St360Options o;
  o.global_merge.hub_min_neighbours = 0;
  EXPECT_NE(o.Validate().message().find("global_merge.hub_min_neighbours"), std::string::npos);
  o = St360Options{};
  o.global_merge.min_affinity_to_within = 1.5;
  EXPECT_NE(o.Validate().message().find("global_merge.min_affinity_to_within"), std::string::npos);
}

TEST(St360Options, RejectsABrokenNetworkOrDoorwayRule) {
  St360Options o;
  o.global_merge.network_min_neighbours = 0;
  EXPECT_NE(o.Validate().message().find("global_merge.network_min_neighbours"), std::string::npos);
  o = St360Options{};
  o.global_merge.network_joiner_min_keyframes = -1;
  EXPECT_NE(o.Validate().message().find("global_merge.network_joiner_min_keyframes"), std::string::npos);
  o = St360Options{};
  o.doorway.settle_keyframes = -1;
  EXPECT_NE(o.Validate().message().find("doorway.settle_keyframes"), std::string::npos) << o.Validate().message();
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

TEST(AblationName, EveryNameParsesBackToItsAblation) {
  EXPECT_EQ(AblationNames(), (std::vector<std::string>{"none", "objects", "covisibility", "merge"}));
  for (Ablation a : {Ablation::kNone, Ablation::kNoObjects, Ablation::kNoCovisibility, Ablation::kNoMerging}) {
    EXPECT_EQ(ParseAblation(AblationName(a)), a);
  }
  EXPECT_FALSE(ParseAblation("doors").has_value());
}

TEST(St360OptionTable, KeysAreMemberPaths) {
  const auto& table = St360OptionTable();
  const auto* threshold = options::FindOption(table, "change.change_threshold");
  ASSERT_NE(threshold, nullptr);
  EXPECT_EQ(threshold->print(St360Options{}), "0.4");
  ASSERT_NE(options::FindOption(table, "doorway.excursion_max_keyframes"), nullptr);
  ASSERT_NE(options::FindOption(table, "release_landmarks"), nullptr);
  for (const auto& option : table) EXPECT_EQ(option.key, option.member);
}

TEST(St360OptionTable, ThePaperPrintedReadsBackAsThePaper) {
  const St360Options paper = St360Options::Paper();
  St360Options read;
  for (const options::OptionLine& line : options::DescribeOptions(St360OptionTable(), paper)) {
    ASSERT_TRUE(options::SetOption(St360OptionTable(), read, line.key, line.value, "test").ok()) << line.key;
  }
  EXPECT_EQ(read, paper);
  EXPECT_NE(read, St360Options{});
}

TEST(St360OptionTable, ValidateNamesTheKeyOfTheBrokenMember) {
  St360Options o;
  ASSERT_TRUE(options::SetOption(St360OptionTable(), o, "loop_closure.max_p_change", "1.5", "test").ok());
  EXPECT_EQ(o.Validate().message(), "loop_closure.max_p_change must be in [0, 1]");
}

}  // namespace
}  // namespace placegraph::mapping::st360
