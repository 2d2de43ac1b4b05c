#include "service/mapping/st360/change_probability.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

ClassCounts Counts(std::initializer_list<std::pair<uint16_t, uint32_t>> entries) {
  ClassCounts c;
  for (auto [id, n] : entries) c.Add(id, n);
  return c;
}

// Eq. 6 as the paper writes it: both cues weighed 1/2 (the defaults depart from it, DEPARTURES.md).
ChangeOptions Paper() {
  ChangeOptions o;
  o.change_threshold = 0.5;
  o.covisibility_weight = 0.5;
  o.object_role = ChangeOptions::ObjectRole::kWeighted;
  o.one_empty_is_change = true;
  return o;
}

TEST(ChangeProbability, AveragesBothCues) {
  // R_Co = 1/4, so P_Co = 3/4; P_Ob = 1/4 (one of four objects has a class seen in one frame only).
  const LandmarkSet cur(std::vector<uint64_t>{1, 2, 3}), ref(std::vector<uint64_t>{3, 4});
  const ClassCounts oc = Counts({{56, 2}}), orf = Counts({{56, 1}, {62, 1}});
  const ChangeEvidence e = ChangeProbability(Paper(), {cur, oc}, {ref, orf});
  ASSERT_TRUE(e.p_co && e.p_ob);
  EXPECT_DOUBLE_EQ(*e.p_co, 0.75);
  EXPECT_DOUBLE_EQ(*e.p_ob, 1.0 / 4.0);
  EXPECT_DOUBLE_EQ(e.p_change, 0.5);
  EXPECT_FALSE(e.changed) << "Eq. 6 asks for P_change over 0.5";
}

TEST(ChangeProbability, AboveThresholdIsAChange) {
  const LandmarkSet cur(std::vector<uint64_t>{1, 2, 3}), ref(std::vector<uint64_t>{4, 5});
  const ClassCounts oc = Counts({{56, 1}}), orf = Counts({{71, 1}});
  const ChangeEvidence e = ChangeProbability(Paper(), {cur, oc}, {ref, orf});
  EXPECT_DOUBLE_EQ(e.p_change, 1.0);
  EXPECT_TRUE(e.changed);
}

TEST(ChangeProbability, NoDetectionsInEitherFrameLeavesCovisibilityAlone) {
  const LandmarkSet cur(std::vector<uint64_t>{1, 2, 3, 4}), ref(std::vector<uint64_t>{3, 4, 5, 6});
  const ClassCounts none;
  const ChangeEvidence e = ChangeProbability(Paper(), {cur, none}, {ref, none});
  EXPECT_FALSE(e.p_ob);
  EXPECT_DOUBLE_EQ(e.p_change, 1.0 - 2.0 / 6.0);
  EXPECT_TRUE(e.changed);
}

TEST(ChangeProbability, DetectionsInOneFrameOnlyCountAsFullSemanticChange) {
  const LandmarkSet ids(std::vector<uint64_t>{1, 2, 3, 4});
  const ClassCounts some = Counts({{56, 1}}), none;
  const ChangeEvidence e = ChangeProbability(Paper(), {ids, some}, {ids, none});
  ASSERT_TRUE(e.p_ob);
  EXPECT_DOUBLE_EQ(*e.p_ob, 1.0);
  EXPECT_DOUBLE_EQ(e.p_change, 0.5);
}

TEST(ChangeProbability, NothingObservedIsNoChange) {
  const ClassCounts none;
  const ChangeEvidence e = ChangeProbability(Paper(), {LandmarkSet(), none}, {LandmarkSet(), none});
  EXPECT_FALSE(e.p_co);
  EXPECT_FALSE(e.p_ob);
  EXPECT_DOUBLE_EQ(e.p_change, 0.0);
  EXPECT_FALSE(e.changed);
}

TEST(ChangeProbability, WithoutObjectsOnlyCovisibilityDecides) {
  ChangeOptions o = Paper();
  o.use_objects = false;
  const LandmarkSet cur(std::vector<uint64_t>{1, 2}), ref(std::vector<uint64_t>{1, 2});
  const ClassCounts a = Counts({{56, 1}}), b = Counts({{71, 1}});
  const ChangeEvidence e = ChangeProbability(o, {cur, a}, {ref, b});
  EXPECT_FALSE(e.p_ob);
  EXPECT_DOUBLE_EQ(e.p_change, 0.0);
}

TEST(ChangeProbability, WithoutCovisibilityOnlyObjectsDecide) {
  ChangeOptions o = Paper();
  o.use_covisibility = false;
  const LandmarkSet cur(std::vector<uint64_t>{1, 2}), ref(std::vector<uint64_t>{3, 4});
  const ClassCounts a = Counts({{56, 1}});
  const ChangeEvidence e = ChangeProbability(o, {cur, a}, {ref, a});
  EXPECT_FALSE(e.p_co);
  EXPECT_DOUBLE_EQ(e.p_change, 0.0);
  EXPECT_FALSE(e.changed);
}

TEST(ChangeProbability, CovisibilityWeightShiftsTheBalance) {
  ChangeOptions o = Paper();
  o.covisibility_weight = 0.8;
  const LandmarkSet cur(std::vector<uint64_t>{1, 2}), ref(std::vector<uint64_t>{3, 4});  // P_Co = 1
  const ClassCounts a = Counts({{56, 1}});                  // P_Ob = 0
  EXPECT_DOUBLE_EQ(ChangeProbability(o, {cur, a}, {ref, a}).p_change, 0.8);
}

}  // namespace
}  // namespace placegraph::mapping::st360
