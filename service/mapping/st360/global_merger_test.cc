#include "service/mapping/st360/global_merger.h"

#include <gtest/gtest.h>

#include "service/mapping/st360/test_keyframes.h"

namespace placegraph::mapping::st360 {
namespace {

using testing::Kf;
using testing::Walls;

class GlobalMergerTest : public ::testing::Test {
 protected:
  uint64_t NewPlace() { return graph_.CreatePlace(log_); }

  // A decided keyframe at (x, y) in `place`, seeing `walls`, indexed as a reference.
  uint32_t Add(uint64_t place, double x, double y, std::vector<uint64_t> walls) {
    const uint32_t robot = store_.RobotIndex("r");
    const uint32_t seq = store_.Add(robot, Kf("r", next_id_++, x, y, std::move(walls)));
    store_[seq].decided = true;
    store_[seq].place = place;
    graph_.AddKeyframe(place, store_.Ref(seq), seq, store_[seq].position, {}, log_);
    index_.Offer(place, seq, store_[seq].position);
    return seq;
  }
  // A room of five keyframes from x0 every 0.5 m.
  uint64_t Room(double x0, std::vector<uint64_t> walls) {
    const uint64_t p = NewPlace();
    for (int i = 0; i < 5; ++i) Add(p, x0 + 0.5 * i, 0.0, walls);
    return p;
  }

  // `n` close keyframe pairs of places `a` and `b` (a == b: inside one place) sharing `r_co`.
  void Pairs(uint64_t a, uint64_t b, int n, double r_co) {
    for (int i = 0; i < n; ++i) affinity_.Observe(a, b, r_co);
  }
  // A hub: `place` with an edge to each of `count` rooms of their own walls, starting at x0.
  void Doors(uint64_t place, double x0, int count) {
    for (int i = 0; i < count; ++i) {
      graph_.Traverse(place, Room(x0 + 10.0 * i, Walls(500 + 100 * static_cast<uint64_t>(x0) + 20 * i, 5)), log_);
    }
  }

  std::optional<GlobalMerger::Merge> Examine(uint64_t place, const GlobalMergeOptions& o,
                                             std::function<bool(uint64_t)> occupied = [](uint64_t) { return false; },
                                             std::function<bool(uint64_t, uint64_t)> separated = nullptr) {
    GlobalMerger merger(o, ChangeOptions{}, 2.0, calibration_);
    return merger.Examine(place, graph_, index_, store_, affinity_, occupied, separated);
  }

  CovisibilityCalibration calibration_{CalibrationOptions{}};  // a tracker that misses nothing
  PlaceMatchOptions match_;
  KeyframeStore store_;
  PlaceGraphBuilder graph_;
  PlaceExtentIndex index_{match_};
  PlaceAffinity affinity_;
  ChangeLog log_;
  uint64_t next_id_ = 1;
};

TEST_F(GlobalMergerTest, ASliverInADoorwayJoinsThePlaceItResemblesDoorwayOrNot) {
  const uint64_t corridor = Room(0.0, Walls(1, 20));
  const uint64_t room = Room(3.5, Walls(101, 20));
  const uint64_t sliver = NewPlace();
  for (int i = 0; i < 6; ++i) Add(sliver, 2.9 + 0.05 * (i % 2), 0.0, Walls(101, 20));  // waiting in the door
  graph_.Traverse(corridor, sliver, log_);
  graph_.Traverse(sliver, room, log_);
  const auto separated = [](uint64_t, uint64_t) { return true; };  // passages both ways
  const auto m = Examine(sliver, GlobalMergeOptions{}, [](uint64_t) { return false; }, separated);
  ASSERT_TRUE(m) << "six keyframes, but 5 cm across between two places";
  EXPECT_EQ(m->rule, GlobalMerger::Rule::kSliver);
  EXPECT_EQ(m->target, room) << "it sees the room's walls";
  GlobalMergeOptions off;
  off.sliver_extent_m = 0.0;
  EXPECT_FALSE(Examine(sliver, off, [](uint64_t) { return false; }, separated));
  // A brief look into a room off the corridor (one neighbour) is kept, however small.
  const uint64_t look = NewPlace();
  Add(look, -2.0, 0.0, Walls(301, 20));
  Add(look, -2.05, 0.0, Walls(301, 20));
  Add(look, -2.1, 0.0, Walls(301, 20));
  graph_.Traverse(corridor, look, log_);
  EXPECT_FALSE(Examine(look, GlobalMergeOptions{}, [](uint64_t) { return false; }, separated));
}

TEST_F(GlobalMergerTest, ASmallPlaceJoinsTheNeighbourItResembles) {
  const uint64_t a = Room(0.0, Walls(1, 20));
  const uint64_t b = Room(3.0, Walls(101, 20));
  const uint64_t small = NewPlace();
  Add(small, 2.7, 0.0, Walls(1, 20));  // nearer to b's keyframes, but sees a's walls
  const auto m = Examine(small, GlobalMergeOptions{});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->source, small);
  EXPECT_EQ(m->target, a);
  EXPECT_EQ(m->rule, GlobalMerger::Rule::kTooFewKeyframes);

  GlobalMergeOptions paper;
  paper.require_same_scene = false;
  const auto nearest = Examine(small, paper);
  ASSERT_TRUE(nearest);
  EXPECT_EQ(nearest->target, b) << "the paper's rule: the nearest surrounding place";
}

TEST_F(GlobalMergerTest, ASmallPlaceLikeNoNeighbourStays) {
  Room(0.0, Walls(1, 20));
  const uint64_t small = NewPlace();
  Add(small, 2.4, 0.0, Walls(301, 20));  // a brief look into a room nobody else saw
  EXPECT_FALSE(Examine(small, GlobalMergeOptions{}));
}

TEST_F(GlobalMergerTest, APlaceARobotIsInStays) {
  const uint64_t a = Room(0.0, Walls(1, 20));
  const uint64_t small = NewPlace();
  Add(small, 2.4, 0.0, Walls(1, 20));
  EXPECT_FALSE(Examine(small, GlobalMergeOptions{}, [&](uint64_t p) { return p == small; }));
  EXPECT_TRUE(Examine(small, GlobalMergeOptions{}, [&](uint64_t p) { return p == a; }));
}

TEST_F(GlobalMergerTest, PlacesWithNearbyCentroidsMergeTheSmallerIntoTheLarger) {
  const uint64_t a = Room(0.0, Walls(1, 20));  // centroid x = 1.0
  const uint64_t b = NewPlace();
  for (double x : {0.3, 0.8, 1.3}) Add(b, x, 0.4, Walls(1, 20));  // centroid (0.8, 0.4)
  const auto m = Examine(a, GlobalMergeOptions{});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->source, b);
  EXPECT_EQ(m->target, a);
  EXPECT_EQ(m->rule, GlobalMerger::Rule::kTooClose);
}

TEST_F(GlobalMergerTest, DistantPlacesOfEnoughKeyframesStay) {
  const uint64_t a = Room(0.0, Walls(1, 20));
  Room(5.0, Walls(1, 20));
  EXPECT_FALSE(Examine(a, GlobalMergeOptions{}));
}

TEST_F(GlobalMergerTest, PlacesAlikeWhereTheyMeetMerge) {
  const uint64_t a = Room(0.0, Walls(1, 20));
  const uint64_t b = Room(10.0, Walls(1, 20));
  for (int i = 0; i < 8; ++i) affinity_.Observe(a, b, 0.7);
  GlobalMergeOptions o;
  o.protect_dead_ends = false;
  const auto m = Examine(a, o);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->rule, GlobalMerger::Rule::kAlike);
  EXPECT_EQ(m->source, b) << "equal sizes: the younger into the older";

  o.affinity_threshold = 0.75;
  EXPECT_FALSE(Examine(a, o));
  o.affinity_threshold = 0.0;
  EXPECT_FALSE(Examine(a, o)) << "off";
}

TEST_F(GlobalMergerTest, TooFewPairsAreNoAffinity) {
  const uint64_t a = Room(0.0, Walls(1, 20));
  const uint64_t b = Room(10.0, Walls(1, 20));
  GlobalMergeOptions o;
  o.protect_dead_ends = false;
  for (int i = 1; i < o.affinity_min_pairs; ++i) affinity_.Observe(a, b, 0.9);
  EXPECT_FALSE(Examine(a, o)) << "one pair short of affinity_min_pairs";
  affinity_.Observe(a, b, 0.9);
  EXPECT_TRUE(Examine(a, o));
}

TEST_F(GlobalMergerTest, ADeadEndDoesNotDissolveIntoAHub) {
  const uint64_t room = Room(0.0, Walls(1, 20));
  const uint64_t hub = Room(10.0, Walls(1, 20));
  for (double x : {20.0, 30.0, 40.0}) graph_.Traverse(hub, Room(x, Walls(500 + static_cast<uint64_t>(x), 5)), log_);
  graph_.Traverse(room, hub, log_);
  for (int i = 0; i < 20; ++i) affinity_.Observe(room, hub, 0.9);
  EXPECT_FALSE(Examine(room, GlobalMergeOptions{}));
  GlobalMergeOptions o;
  o.protect_dead_ends = false;
  EXPECT_TRUE(Examine(room, o));
}

TEST_F(GlobalMergerTest, TwoHubsMergeFromTheLowerHubThreshold) {
  const uint64_t a = Room(0.0, Walls(1, 20));
  const uint64_t b = Room(10.0, Walls(1, 20));
  const uint64_t c = Room(20.0, Walls(1, 20));
  Doors(a, 30.0, 3);
  Doors(b, 60.0, 3);
  Pairs(a, b, 8, 0.45);
  Pairs(c, b, 8, 0.45);
  for (uint64_t p : {a, b, c}) Pairs(p, p, 8, 0.5);  // a corridor turns: not much more alike inside
  const auto m = Examine(a, GlobalMergeOptions{});
  ASSERT_TRUE(m) << "two corridor pieces with doors off them, split at a corner";
  EXPECT_EQ(m->rule, GlobalMerger::Rule::kAlike);
  EXPECT_FALSE(Examine(c, GlobalMergeOptions{})) << "c has no neighbours: not a hub, 0.45 < 0.55";
  GlobalMergeOptions o;
  o.hub_affinity_threshold = 0.0;
  EXPECT_FALSE(Examine(a, o)) << "off: affinity_threshold for hubs too";
  o.hub_affinity_threshold = 0.4;
  o.hub_min_neighbours = 4;
  EXPECT_FALSE(Examine(a, o)) << "three neighbours make no hub of four";
}

TEST_F(GlobalMergerTest, APlaceAlikeWhereTheyMeetButMoreSoInsideStays) {
  const uint64_t room = Room(0.0, Walls(1, 20));
  const uint64_t corridor = Room(10.0, Walls(1, 20));
  Pairs(room, corridor, 8, 0.6);
  Pairs(room, room, 8, 0.95);
  GlobalMergeOptions o;
  o.protect_dead_ends = false;
  EXPECT_FALSE(Examine(room, o)) << "0.6 < 0.7 x 0.95: a room seen through a wide opening";
  EXPECT_FALSE(Examine(corridor, o)) << "the rule is symmetric";
  o.min_affinity_to_within = 0.0;
  EXPECT_TRUE(Examine(room, o)) << "off";
  o.min_affinity_to_within = 0.7;
  Pairs(room, room, 24, 0.6);  // within: (8 x 0.95 + 24 x 0.6) / 32 = 0.69
  EXPECT_TRUE(Examine(room, o)) << "as alike across as 0.7 of inside: one place";
}

TEST_F(GlobalMergerTest, CorridorNetworkPiecesMergeWithoutTheCoherenceRule) {
  const uint64_t a = Room(0.0, Walls(1, 20));
  const uint64_t b = Room(10.0, Walls(1, 20));
  Doors(a, 30.0, 5);
  Doors(b, 90.0, 5);
  Pairs(a, b, 8, 0.45);
  Pairs(a, a, 8, 0.8);
  Pairs(b, b, 8, 0.8);
  GlobalMergeOptions o;
  o.network_min_keyframes = 6;
  EXPECT_FALSE(Examine(a, o)) << "pieces of five keyframes are no network pieces: 0.45 < 0.7 x 0.8";
  o.network_min_keyframes = 5;
  o.network_min_neighbours = 6;
  EXPECT_FALSE(Examine(a, o)) << "five doors are fewer than six";
  o.network_min_neighbours = 5;
  const auto m = Examine(a, o);
  ASSERT_TRUE(m) << "two large hubs: pieces of the corridor network every robot walks";
  EXPECT_EQ(m->rule, GlobalMerger::Rule::kAlike);
  o.network_min_keyframes = 0;
  EXPECT_FALSE(Examine(a, o)) << "off";
}

TEST_F(GlobalMergerTest, AHubJoinsALargerNetworkPieceWithoutTheCoherenceRule) {
  const uint64_t network = Room(0.0, Walls(1, 20));
  for (int i = 0; i < 5; ++i) Add(network, 2.5 + 0.5 * i, 0.0, Walls(1, 20));  // ten keyframes
  const uint64_t piece = Room(10.0, Walls(1, 20));  // five
  Doors(network, 30.0, 5);
  Doors(piece, 90.0, 3);
  Pairs(network, piece, 8, 0.45);
  Pairs(network, network, 8, 0.8);
  Pairs(piece, piece, 8, 0.8);
  GlobalMergeOptions o;
  o.network_min_keyframes = 10;
  o.network_joiner_min_keyframes = 0;
  EXPECT_FALSE(Examine(piece, o)) << "off: the piece has three neighbours, no network piece; 0.45 < 0.7 x 0.8";
  o.network_joiner_min_keyframes = 6;
  EXPECT_FALSE(Examine(piece, o)) << "five keyframes are fewer than six";
  o.network_joiner_min_keyframes = 5;
  const auto m = Examine(piece, o);
  ASSERT_TRUE(m) << "a hub beside a larger network piece is a piece of the corridor too";
  EXPECT_EQ(m->source, piece);
  EXPECT_EQ(m->target, network);
  o.network_min_keyframes = 11;
  EXPECT_FALSE(Examine(piece, o)) << "the larger one is no network piece either";
  o.network_min_keyframes = 10;
  o.hub_min_neighbours = 4;
  EXPECT_FALSE(Examine(piece, o)) << "three neighbours make no hub: the rule is for hubs only";
}

TEST_F(GlobalMergerTest, PlacesADoorwaySeparatesNeverMerge) {
  const uint64_t room = Room(0.0, Walls(1, 20));
  const uint64_t small = NewPlace();
  Add(small, 0.5, 0.2, Walls(1, 20));
  const auto apart = [&](uint64_t x, uint64_t y) { return std::minmax(x, y) == std::minmax(room, small); };
  ASSERT_TRUE(Examine(small, GlobalMergeOptions{})) << "a one-keyframe place like its neighbour joins it";
  EXPECT_FALSE(Examine(small, GlobalMergeOptions{}, [](uint64_t) { return false; }, apart));
}

TEST_F(GlobalMergerTest, RunMergesEveryChangedPlaceUntilNoneIsLeft) {
  const uint64_t a = Room(0.0, Walls(1, 20));
  const uint64_t s1 = NewPlace(), s2 = NewPlace();
  Add(s1, 2.4, 0.0, Walls(1, 20));
  Add(s2, 2.6, 0.2, Walls(1, 20));
  GlobalMerger merger(GlobalMergeOptions{}, ChangeOptions{}, 2.0, calibration_);
  merger.MarkChanged(s1);
  merger.MarkChanged(s2);
  std::vector<GlobalMerger::Merge> merges;
  merger.Run(graph_, index_, store_, affinity_, [](uint64_t) { return false; }, [&](const GlobalMerger::Merge& m) {
    merges.push_back(m);
    graph_.Merge(m.source, m.target, log_);
    index_.Relabel(m.source, m.target);
  });
  ASSERT_EQ(merges.size(), 2u);
  EXPECT_EQ(graph_.Live(s1), a);
  EXPECT_EQ(graph_.Live(s2), a);
}

}  // namespace
}  // namespace placegraph::mapping::st360
