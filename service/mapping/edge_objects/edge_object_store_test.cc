#include "service/mapping/edge_objects/edge_object_store.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::edge_objects {
namespace {

const EdgeGeometry kEdge{7, 4, 5, {0, 0}, {10, 0}};

EdgeGeometryOf Only(const EdgeGeometry& edge) {
  return [edge](uint64_t id) -> std::optional<EdgeGeometry> {
    if (id == edge.edge_id) return edge;
    return std::nullopt;
  };
}

TEST(EdgeObjectStore, APassPlacesItsObjectsOnTheEdgeFromItsReferenceJunction) {
  EdgeObjectStore store{EdgeObjectOptions()};
  store.AddPass(kEdge, 1, {{58, {3, 1.5}}});
  const std::vector<core::EdgeObject> objects = store.Objects(Only(kEdge));
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0], (core::EdgeObject{1, 7, 58, 4, 3.0, 1.5, 1, 1, 0}));
}

TEST(EdgeObjectStore, RepeatedPassesRefineByTheRunningMeanAndBothDirectionsMakeTheFlagZero) {
  EdgeObjectStore store{EdgeObjectOptions()};
  store.AddPass(kEdge, 1, {{58, {3, 1.5}}});
  store.AddPass(kEdge, 1, {{58, {3.3, 1.2}}});
  store.AddPass(kEdge, -1, {{58, {3.6, 1.5}}});
  const std::vector<core::EdgeObject> objects = store.Objects(Only(kEdge));
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_NEAR(objects[0].d_n_m, 3.3, 1e-12);
  EXPECT_NEAR(objects[0].d_e_m, 1.4, 1e-12);
  EXPECT_EQ(objects[0].observations, 3u);
  EXPECT_EQ(objects[0].visibility, 0);
}

TEST(EdgeObjectStore, AnObjectNotSeenOverMorePassesThanTheLimitFades) {
  EdgeObjectOptions options;
  options.max_missed_passes = 2;
  EdgeObjectStore store{options};
  store.AddPass(kEdge, 1, {{58, {3, 1.5}}});
  store.AddPass(kEdge, 1, {});
  store.AddPass(kEdge, 1, {});
  ASSERT_EQ(store.Objects(Only(kEdge)).size(), 1u);
  EXPECT_EQ(store.Objects(Only(kEdge))[0].missed_passes, 2u);
  store.AddPass(kEdge, 1, {});
  EXPECT_TRUE(store.Objects(Only(kEdge)).empty());
}

TEST(EdgeObjectStore, APassTheOtherWayCannotMissAnObjectSeenOnlyOneWay) {
  EdgeObjectOptions options;
  options.max_missed_passes = 1;
  EdgeObjectStore store{options};
  store.AddPass(kEdge, 1, {{58, {3, 1.5}}});
  for (int k = 0; k < 3; ++k) store.AddPass(kEdge, -1, {});
  ASSERT_EQ(store.Objects(Only(kEdge)).size(), 1u);
  EXPECT_EQ(store.Objects(Only(kEdge))[0].missed_passes, 0u);
}

TEST(EdgeObjectStore, AnEdgeThatSwapsItsEndsReExpressesItsObjects) {
  EdgeObjectStore store{EdgeObjectOptions()};
  store.AddPass(kEdge, 1, {{58, {3, 1.5}}});
  const EdgeGeometry swapped{7, 2, 4, {10, 0}, {0, 0}};  // junction 5 merged into a junction 2
  const std::vector<core::EdgeObject> objects = store.Objects(Only(swapped));
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].reference_junction, 2u);
  EXPECT_NEAR(objects[0].d_n_m, 7, 1e-12);
  EXPECT_NEAR(objects[0].d_e_m, -1.5, 1e-12);
  EXPECT_EQ(objects[0].visibility, -1) << "seen travelling towards the new reference";
}

TEST(EdgeObjectStore, ChangesNameWhatDiffersAndWhatIsGone) {
  EdgeObjectStore store{EdgeObjectOptions()};
  store.AddPass(kEdge, 1, {{58, {3, 1.5}}, {13, {6, -1}}});
  EXPECT_EQ(store.TakeChanges(Only(kEdge)).upserted.size(), 2u);
  store.AddPass(kEdge, 1, {{58, {3.2, 1.5}}, {13, {6, -1}}});
  EdgeObjectStore::Changes changes = store.TakeChanges(Only(kEdge));
  EXPECT_EQ(changes.upserted.size(), 2u) << "both seen again: observations changed";
  EXPECT_TRUE(store.TakeChanges(Only(kEdge)).upserted.empty()) << "nothing new";
  store.RemoveEdge(7);
  changes = store.TakeChanges(Only(kEdge));
  ASSERT_EQ(changes.removed.size(), 2u);
  EXPECT_EQ(changes.removed[0].object_id, 1u);
  EXPECT_EQ(changes.removed[1].object_id, 2u);
}

}  // namespace
}  // namespace placegraph::mapping::edge_objects
