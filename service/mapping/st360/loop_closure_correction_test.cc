#include "service/mapping/st360/loop_closure_correction.h"

#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "service/mapping/st360/test_keyframes.h"

namespace placegraph::mapping::st360 {
namespace {

using testing::Kf;

class LoopClosureCorrectionTest : public ::testing::Test {
 protected:
  uint32_t Add(uint64_t place, bool decided = true) {
    const uint32_t seq = store_.Add(store_.RobotIndex("r"), Kf("r", next_id_++, 0.0, 0.0, {1, 2, 3}));
    store_[seq].decided = decided;
    store_[seq].place = place;
    if (place != 0) graph_.AddKeyframe(place, store_.Ref(seq), seq, store_[seq].position, {}, log_);
    return seq;
  }
  LoopClosureCorrection Correction(const LoopClosureMergeOptions& o, double p_change, bool separated = false) {
    return LoopClosureCorrection(
        o, store_, graph_, [p_change](uint32_t, uint32_t) { return p_change; },
        [separated](uint64_t, uint64_t) { return separated; });
  }
  LoopClosureCorrection::Merge Record() {
    return [this](uint64_t source, uint64_t target) { merges_.emplace_back(source, target); };
  }

  KeyframeStore store_;
  PlaceGraphBuilder graph_;
  ChangeLog log_;
  uint64_t next_id_ = 1;
  std::vector<std::pair<uint64_t, uint64_t>> merges_;
};

TEST_F(LoopClosureCorrectionTest, TheCurrentPlaceJoinsTheMatchedPlaceWhenTheScenesAgree) {
  const uint64_t a = graph_.CreatePlace(log_), b = graph_.CreatePlace(log_);
  const uint32_t current = Add(a), matched = Add(b);
  Correction({}, 0.1).Offer(current, matched, Record());
  ASSERT_EQ(merges_.size(), 1u);
  EXPECT_EQ(merges_[0], std::make_pair(a, b));
}

TEST_F(LoopClosureCorrectionTest, NoMergeAcrossADoorwayOrAboveMaxPChangeOrWhenSwitchedOff) {
  const uint64_t a = graph_.CreatePlace(log_), b = graph_.CreatePlace(log_);
  const uint32_t current = Add(a), matched = Add(b);
  Correction({}, 0.1, /*separated=*/true).Offer(current, matched, Record());
  Correction({}, LoopClosureMergeOptions{}.max_p_change + 0.1).Offer(current, matched, Record());
  LoopClosureMergeOptions off;
  off.enabled = false;
  Correction(off, 0.0).Offer(current, matched, Record());
  EXPECT_TRUE(merges_.empty());
}

TEST_F(LoopClosureCorrectionTest, AClosureWaitsForItsKeyframesToBeDecided) {
  const uint64_t a = graph_.CreatePlace(log_), b = graph_.CreatePlace(log_);
  const uint32_t current = Add(a, /*decided=*/false), matched = Add(b);
  LoopClosureCorrection correction = Correction({}, 0.0);
  correction.Offer(current, matched, Record());
  EXPECT_TRUE(merges_.empty());
  store_[current].decided = true;
  correction.Retry(Record());
  ASSERT_EQ(merges_.size(), 1u);
  correction.Retry(Record());
  EXPECT_EQ(merges_.size(), 1u) << "a judged closure is not kept";
}

TEST_F(LoopClosureCorrectionTest, ClearDropsTheWaitingClosures) {
  const uint64_t a = graph_.CreatePlace(log_), b = graph_.CreatePlace(log_);
  const uint32_t current = Add(a, /*decided=*/false), matched = Add(b);
  LoopClosureCorrection correction = Correction({}, 0.0);
  correction.Offer(current, matched, Record());
  correction.Clear();
  store_[current].decided = true;
  correction.Retry(Record());
  EXPECT_TRUE(merges_.empty());
}

}  // namespace
}  // namespace placegraph::mapping::st360
