#include "service/mapping/st360/local_consistency_filter.h"

#include <gtest/gtest.h>

#include "service/mapping/st360/test_keyframes.h"

namespace placegraph::mapping::st360 {
namespace {

using testing::Kf;
using testing::Walls;

class LocalConsistencyFilterTest : public ::testing::Test {
 protected:
  // A decided keyframe of robot "r" at x in `place`, seeing `walls`.
  uint32_t Add(double x, uint64_t place, std::vector<uint64_t> walls) {
    const uint32_t robot = store_.RobotIndex("r");
    const uint32_t seq = store_.Add(robot, Kf("r", next_id_++, x, 0.0, std::move(walls)));
    store_[seq].decided = true;
    store_[seq].place = place;
    filter_.Add(seq, store_[seq].position);
    return seq;
  }

  std::optional<LocalConsistencyFilter::Vote> Poll(uint32_t seq) {
    return filter_.Poll(seq, store_, [](uint64_t p) { return p; }, store_[seq].place, nullptr);
  }

  LocalConsistencyOptions options_;  // t = 0.8, three vital frames
  KeyframeStore store_;
  LocalConsistencyFilter filter_{options_};
  uint64_t next_id_ = 1;
};

TEST_F(LocalConsistencyFilterTest, VitalFramesVoteForTheirPlace) {
  Add(0.0, 1, Walls(1, 20));
  Add(0.5, 1, Walls(1, 20));
  Add(1.0, 1, Walls(2, 20));   // R_Co 19/21: vital
  Add(1.2, 2, Walls(50, 20));  // shares nothing: not vital
  const uint32_t current = Add(0.8, 3, Walls(1, 20));
  const auto vote = Poll(current);
  ASSERT_TRUE(vote);
  EXPECT_EQ(vote->place, 1u);
  EXPECT_EQ(vote->votes, 3);
  EXPECT_EQ(vote->vital_frames, 3);
  EXPECT_EQ(vote->current_votes, 0);
}

TEST_F(LocalConsistencyFilterTest, TooFewVitalFramesStartNoCorrection) {
  Add(0.0, 1, Walls(1, 20));
  Add(0.5, 1, Walls(1, 20));
  Add(0.4, 2, Walls(11, 20));  // R_Co 10/30: not vital
  EXPECT_FALSE(Poll(Add(0.8, 3, Walls(1, 20))));
}

TEST_F(LocalConsistencyFilterTest, FramesBeyondTheRadiusDoNotVote) {
  for (double x : {5.0, 5.2, 5.4}) Add(x, 1, Walls(1, 20));
  EXPECT_FALSE(Poll(Add(0.0, 3, Walls(1, 20))));
}

TEST_F(LocalConsistencyFilterTest, SkippedFramesDoNotVote) {
  const uint32_t a = Add(0.0, 1, Walls(1, 20));
  Add(0.2, 1, Walls(1, 20));
  Add(0.4, 1, Walls(1, 20));
  const uint32_t current = Add(0.8, 3, Walls(1, 20));
  EXPECT_FALSE(filter_.Poll(current, store_, [](uint64_t p) { return p; }, 3, [&](uint32_t s) { return s == a; }));
}

// Correction: the vote acted on, over a real place graph.
class LocalConsistencyCorrectionTest : public ::testing::Test {
 protected:
  uint32_t Add(double x, uint64_t place, std::vector<uint64_t> walls) {
    const uint32_t seq = store_.Add(store_.RobotIndex("r"), Kf("r", next_id_++, x, 0.0, std::move(walls)));
    store_[seq].decided = true;
    store_[seq].place = place;
    graph_.AddKeyframe(place, store_.Ref(seq), seq, store_[seq].position, {}, log_);
    filter_.Add(seq, store_[seq].position);
    return seq;
  }
  std::optional<uint64_t> Correction(uint32_t seq, bool separated = false) {
    return filter_.Correction(
        seq, store_, graph_, nullptr, [separated](uint64_t, uint64_t) { return separated; }, 1.0);
  }

  LocalConsistencyOptions options_;
  KeyframeStore store_;
  PlaceGraphBuilder graph_;
  ChangeLog log_;
  LocalConsistencyFilter filter_{options_};
  uint64_t next_id_ = 1;
};

TEST_F(LocalConsistencyCorrectionTest, ASmallPlaceInsideAnotherJoinsIt) {
  const uint64_t room = graph_.CreatePlace(log_);
  const uint64_t sliver = graph_.CreatePlace(log_);
  for (double x : {0.0, 0.3, 0.6, 0.9}) Add(x, room, Walls(1, 20));
  const uint32_t current = Add(0.5, sliver, Walls(1, 20));
  EXPECT_EQ(Correction(current), room);
  EXPECT_EQ(Correction(current, /*separated=*/true), std::nullopt) << "a doorway between them";
}

TEST_F(LocalConsistencyCorrectionTest, TheLargerPlaceIsNeverDissolvedIntoTheSmaller) {
  const uint64_t room = graph_.CreatePlace(log_);
  const uint64_t corridor = graph_.CreatePlace(log_);
  for (double x : {0.0, 0.3, 0.6}) Add(x, room, Walls(1, 20));
  for (double x : {5.0, 5.5, 6.0, 6.5}) Add(x, corridor, Walls(501, 20));  // far away: more keyframes
  const uint32_t current = Add(0.5, corridor, Walls(1, 20));
  EXPECT_EQ(Correction(current), std::nullopt) << "the corridor (5) is larger than the room (3)";
}

}  // namespace
}  // namespace placegraph::mapping::st360
