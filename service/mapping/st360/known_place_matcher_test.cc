#include "service/mapping/st360/known_place_matcher.h"

#include <gtest/gtest.h>

#include "service/mapping/st360/covisibility.h"
#include "service/mapping/st360/test_keyframes.h"

namespace placegraph::mapping::st360 {
namespace {

using testing::Kf;
using testing::Walls;

// Places of reference keyframes; P_change is 1 - R_Co over landmark ids (the co-visibility cue alone).
class KnownPlaceMatcherTest : public ::testing::Test {
 protected:
  uint32_t Add(const std::string& robot, uint64_t place, double x, std::vector<uint64_t> walls, bool index = true) {
    const uint32_t seq = store_.Add(store_.RobotIndex(robot), Kf(robot, next_id_++, x, 0.0, std::move(walls)));
    store_[seq].decided = true;
    store_[seq].place = place;
    if (place != 0) graph_.AddKeyframe(place, store_.Ref(seq), seq, store_[seq].position, {}, log_);
    if (index && place != 0) index_.Offer(place, seq, store_[seq].position);
    return seq;
  }
  KnownPlaceMatcher Matcher(const PlaceMatchOptions& o) {
    return KnownPlaceMatcher(o, store_, index_, graph_, [this](uint32_t a, uint32_t b) {
      return 1.0 - CovisibilityRatio(store_[a].landmarks, store_[b].landmarks);
    });
  }

  PlaceMatchOptions options_;
  KeyframeStore store_;
  PlaceGraphBuilder graph_;
  PlaceExtentIndex index_{options_};
  ChangeLog log_;
  uint64_t next_id_ = 1;
};

TEST_F(KnownPlaceMatcherTest, AKeyframeJoinsTheNearbyPlaceThatSeesWhatItSees) {
  const uint64_t kitchen = graph_.CreatePlace(log_);
  const uint64_t hall = graph_.CreatePlace(log_);
  Add("a", kitchen, 0.0, Walls(1, 20));
  Add("a", hall, 1.0, Walls(101, 20));
  const uint32_t b = Add("b", 0, 0.5, Walls(1, 18), /*index=*/false);  // another robot, in the kitchen
  const KnownPlaceMatcher matcher = Matcher(options_);
  const auto resemblances = matcher.Resemblances(b, std::nullopt);
  ASSERT_EQ(resemblances.size(), 2u);
  EXPECT_EQ(resemblances[0].first, kitchen);
  EXPECT_LT(resemblances[0].second, resemblances[1].second);
  EXPECT_EQ(matcher.Match(b, std::nullopt), kitchen);
  EXPECT_EQ(matcher.Match(b, std::nullopt, /*excluded=*/kitchen), std::nullopt) << "the hall shares nothing";
}

TEST_F(KnownPlaceMatcherTest, NoPlaceIsJoinedAboveTheJoinThresholdOrBeyondTheSearchRadius) {
  const uint64_t room = graph_.CreatePlace(log_);
  Add("a", room, 0.0, Walls(1, 20));
  const uint32_t unlike = Add("b", 0, 0.5, Walls(11, 20), /*index=*/false);  // shares half: P_change 2/3
  EXPECT_EQ(Matcher(options_).Match(unlike, std::nullopt), std::nullopt);
  const uint32_t far = Add("b", 0, options_.search_radius_m + 1.0, Walls(1, 20), /*index=*/false);
  EXPECT_EQ(Matcher(options_).Match(far, std::nullopt), std::nullopt);
}

TEST_F(KnownPlaceMatcherTest, TheRobotsOwnNewerKeyframesAreNotCompared) {
  const uint64_t room = graph_.CreatePlace(log_);
  const uint32_t reference = Add("a", room, 0.0, Walls(201, 5));
  Add("a", room, 0.2, Walls(1, 20));  // newer than the reference: Algorithm 1 avoids it
  const uint32_t current = Add("a", 0, 0.4, Walls(1, 20), /*index=*/false);
  const KnownPlaceMatcher matcher = Matcher(options_);
  EXPECT_EQ(matcher.Match(current, std::nullopt), room);
  EXPECT_EQ(matcher.Match(current, reference), std::nullopt);
}

TEST_F(KnownPlaceMatcherTest, ABetterPlaceNeedsTheSwitchMargin) {
  const uint64_t corridor = graph_.CreatePlace(log_);
  const uint64_t office = graph_.CreatePlace(log_);
  const uint32_t reference = Add("a", corridor, 0.0, Walls(1, 20));
  Add("b", office, 1.0, Walls(101, 20));
  const uint32_t current = Add("a", 0, 0.5, Walls(101, 20), /*index=*/false);
  // Against its reference P_change is 1 - 0 = 1 in truth; say the change test read 0.3 (no change).
  EXPECT_EQ(Matcher(options_).Better(current, reference, corridor, 0.3), office);
  // Within the margin of the current place's own figure: it stays.
  EXPECT_EQ(Matcher(options_).Better(current, reference, corridor, 0.1), std::nullopt);
  PlaceMatchOptions off = options_;
  off.switch_margin = 0.0;
  EXPECT_EQ(Matcher(off).Better(current, reference, corridor, 0.3), std::nullopt);
}

}  // namespace
}  // namespace placegraph::mapping::st360
