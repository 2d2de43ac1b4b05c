#include "service/mapping/junction_layer/junction_clusters.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::junction_layer {
namespace {

using core::JunctionType;
using Kind = core::JunctionChange::Kind;

Observation At(double x, double y, JunctionType type, uint64_t keyframe = 1) {
  return {Eigen::Vector2d(x, y), type, {"r1", keyframe}};
}

TEST(JunctionClusters, OneObservationIsACandidateNotAJunction) {
  JunctionClusters clusters({});
  std::vector<core::JunctionChange> changes;
  clusters.Add(At(0, 0, JunctionType::kT), changes);
  EXPECT_TRUE(changes.empty()) << "N_min = 2";
  ASSERT_EQ(clusters.clusters().size(), 1u);
  EXPECT_EQ(clusters.clusters().begin()->second.junction_id, 0u);
}

TEST(JunctionClusters, TwoObservationsWithinDmaxMakeAJunctionAtTheirCentroid) {
  JunctionClusters clusters({});
  std::vector<core::JunctionChange> changes;
  clusters.Add(At(0, 0, JunctionType::kT, 1), changes);
  const uint64_t id = clusters.Add(At(1.5, 0, JunctionType::kT, 2), changes);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0], (core::JunctionChange{Kind::kJunctionCreated, 1, 0}));
  const core::Junction j = clusters.Find(id)->AsJunction();
  EXPECT_EQ(j.id, 1u);
  EXPECT_EQ(j.type, JunctionType::kT);
  EXPECT_DOUBLE_EQ(j.position.x(), 0.75);
  EXPECT_EQ(j.observations, 2u);
}

TEST(JunctionClusters, ObservationsFartherApartThanDmaxMakeTwoJunctions) {
  JunctionClusters clusters({});
  std::vector<core::JunctionChange> changes;
  for (double x : {0.0, 0.4, 10.0, 10.4}) clusters.Add(At(x, 0, JunctionType::kEnd), changes);
  EXPECT_EQ(changes.size(), 2u);
  EXPECT_EQ(clusters.clusters().size(), 2u);
  EXPECT_EQ(clusters.Near({10.2, 0}, 1.0).size(), 1u);
}

TEST(JunctionClusters, TheTypeIsTheVoteAndThePositionItsObservationsCentroid) {
  JunctionClusters clusters({});
  std::vector<core::JunctionChange> changes;
  uint64_t id = 0;
  for (double x : {0.0, 0.2, 0.4}) id = clusters.Add(At(x, 0, JunctionType::kT), changes);
  id = clusters.Add(At(1.0, 1.0, JunctionType::kL), changes);
  const Cluster& c = *clusters.Find(id);
  EXPECT_EQ(c.type(), JunctionType::kT);
  EXPECT_NEAR(c.position().x(), 0.2, 1e-12) << "the T observations' centroid, not the L's";
  EXPECT_NEAR(c.position().y(), 0.0, 1e-12);
  EXPECT_EQ(c.total(), 4u);
}

TEST(JunctionClusters, TheVoteFollowsTheRecentWindow) {
  JunctionClusters clusters({.vote_window = 4});
  std::vector<core::JunctionChange> changes;
  uint64_t id = 0;
  for (int i = 0; i < 6; ++i) id = clusters.Add(At(0.1 * i, 0, JunctionType::kCross), changes);
  for (int i = 0; i < 3; ++i) id = clusters.Add(At(0.1 * i, 0, JunctionType::kT), changes);
  EXPECT_EQ(clusters.Find(id)->type(), JunctionType::kT) << "a branch closed: the last 4 are 3 T, 1 CROSS";
}

TEST(JunctionClusters, TwoApproachesToOneJunctionMergeIntoTheOlder) {
  JunctionClusters clusters({});
  std::vector<core::JunctionChange> changes;
  // From the west and from the east, 3.4 m apart (more than 3/4 d_max): two junctions at first.
  clusters.Add(At(-1.8, 0, JunctionType::kT), changes);
  clusters.Add(At(-1.6, 0, JunctionType::kT), changes);
  clusters.Add(At(1.8, 0, JunctionType::kT), changes);
  clusters.Add(At(1.6, 0, JunctionType::kT), changes);
  ASSERT_EQ(clusters.clusters().size(), 2u);
  changes.clear();
  // A robot seen in the middle pulls the first centroid within d_max / 2 of the second.
  const uint64_t id = clusters.Add(At(0.0, 0, JunctionType::kT), changes);
  ASSERT_EQ(clusters.clusters().size(), 1u);
  EXPECT_NE(std::find(changes.begin(), changes.end(), core::JunctionChange{Kind::kJunctionMerged, 2, 1}), changes.end());
  EXPECT_EQ(clusters.Find(id)->junction_id, 1u);
  EXPECT_NEAR(clusters.Find(id)->position().x(), 0.0, 1e-9);
  EXPECT_EQ(clusters.FindJunction(2), nullptr);
  EXPECT_EQ(clusters.TakeMerges().size(), 1u);
}

TEST(JunctionClusters, AClusterSeenInFewOfTheScansNearItIsNoJunction) {
  JunctionClusters clusters({});  // min_support 0.6
  std::vector<core::JunctionChange> changes;
  clusters.Add(At(0, 0, JunctionType::kT), changes);
  for (int i = 0; i < 3; ++i) clusters.Expose({0.5, 0});  // three scans nearby said NONE
  clusters.Expose({0.2, 0});
  const uint64_t id = clusters.Add(At(0.2, 0, JunctionType::kT), changes);
  EXPECT_TRUE(changes.empty()) << "2 observations of 4 exposures: an open door read as a T now and then";
  clusters.Expose({0.1, 0});
  clusters.Add(At(0.1, 0, JunctionType::kT), changes);
  EXPECT_EQ(changes, (std::vector<core::JunctionChange>{{Kind::kJunctionCreated, 1, 0}})) << "3 of 5: a junction";
  EXPECT_NE(clusters.Find(id)->junction_id, 0u);
}

TEST(JunctionClusters, AnAdmissionKeepsACandidateOutUntilItAdmitsItsKeyframe) {
  JunctionClusters clusters({});
  bool corridor = false;
  clusters.SetAdmission([&](const core::KeyframeRef&) { return corridor; });
  std::vector<core::JunctionChange> changes;
  clusters.Add(At(0, 0, JunctionType::kEnd), changes);
  clusters.Add(At(0.1, 0, JunctionType::kEnd), changes);
  EXPECT_TRUE(changes.empty()) << "its place is no corridor (yet)";
  corridor = true;
  clusters.Add(At(0.2, 0, JunctionType::kEnd), changes);
  EXPECT_EQ(changes.size(), 1u);
}

TEST(JunctionClusters, RemovingAJunctionSaysSo) {
  JunctionClusters clusters({});
  std::vector<core::JunctionChange> changes;
  clusters.Add(At(0, 0, JunctionType::kEnd), changes);
  const uint64_t id = clusters.Add(At(0, 0.2, JunctionType::kEnd), changes);
  changes.clear();
  clusters.Remove(id, changes);
  EXPECT_EQ(changes, (std::vector<core::JunctionChange>{{Kind::kJunctionRemoved, 1, 0}}));
  EXPECT_TRUE(clusters.clusters().empty());
}

TEST(JunctionClusteringOptions, ValidateNamesTheBrokenRule) {
  EXPECT_TRUE(JunctionClusteringOptions{}.Validate().ok());
  EXPECT_EQ(JunctionClusteringOptions{.d_max_m = 0}.Validate().message(), "d_max_m must be > 0");
  EXPECT_EQ(JunctionClusteringOptions{.n_min = 0}.Validate().message(), "n_min must be >= 1");
}

}  // namespace
}  // namespace placegraph::mapping::junction_layer
