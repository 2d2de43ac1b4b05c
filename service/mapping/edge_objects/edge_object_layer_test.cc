#include "service/mapping/edge_objects/edge_object_layer.h"

#include <gtest/gtest.h>

#include "service/mapping/edge_objects/test_scene.h"

namespace placegraph::mapping::edge_objects {
namespace {

using testing::KeyframeAt;
using testing::SceneObject;
using testing::SeenFrom;

// Junction 1 at (0, 0), junction 2 at (12, 0): corridor edge 9 between them.
const EdgeGeometry kEdge{9, 1, 2, {0, 0}, {12, 0}};

std::optional<EdgeGeometry> Geometry(uint64_t id) {
  if (id == kEdge.edge_id) return kEdge;
  return std::nullopt;
}

// Drives `robot` along the edge (forward: from junction 1) with keyframes from `first_id`,
// announcing the traversal once past the far end as the junction layer does.
uint64_t Drive(EdgeObjectLayer& layer, const std::string& robot, uint64_t first_id, bool forward,
               const std::vector<SceneObject>& objects) {
  uint64_t id = first_id;
  const double yaw = forward ? 0 : M_PI;
  for (int step = 0; step <= 28; ++step) {
    const double x = forward ? -1 + 0.5 * step : 13 - 0.5 * step;
    const Eigen::Vector2d at(x, 0);
    layer.AddKeyframe(KeyframeAt(robot, id, at, yaw));
    core::DetectionSet set;
    set.robot_id = robot;
    set.keyframe_id = id;
    set.detections = SeenFrom(at, yaw, objects);
    layer.AddDetections(set);
    ++id;
    if (step == 27) layer.AddTraversal(robot, kEdge.edge_id, forward ? 1 : 2);
  }
  return id;
}

TEST(EdgeObjectLayer, ObjectsSeenOnATraversalArePlacedOnItsEdge) {
  EdgeObjectLayer layer(EdgeObjectOptions(), Geometry);
  const std::vector<SceneObject> objects = {{58, {4, 1.5}}, {13, {8, -1.2}}};
  Drive(layer, "r1", 1, true, objects);
  layer.Flush();
  std::vector<core::EdgeObject> placed = layer.store().Objects(Geometry);
  ASSERT_EQ(placed.size(), 2u);
  for (const core::EdgeObject& o : placed) {
    EXPECT_EQ(o.edge_id, 9u);
    EXPECT_EQ(o.reference_junction, 1u);
    EXPECT_EQ(o.visibility, 1) << "seen travelling away from junction 1 only";
    if (o.class_id == 58) {
      EXPECT_NEAR(o.d_n_m, 4, 1e-6);
      EXPECT_NEAR(o.d_e_m, 1.5, 1e-6);
    } else {
      EXPECT_NEAR(o.d_n_m, 8, 1e-6);
      EXPECT_NEAR(o.d_e_m, -1.2, 1e-6);
    }
  }
}

TEST(EdgeObjectLayer, TwoRobotsPassingBothWaysRefineOneObjectEach) {
  EdgeObjectLayer layer(EdgeObjectOptions(), Geometry);
  const std::vector<SceneObject> objects = {{58, {4, 1.5}}};
  Drive(layer, "r1", 1, true, objects);
  Drive(layer, "r2", 1, false, objects);
  layer.Flush();
  std::vector<core::EdgeObject> placed = layer.store().Objects(Geometry);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_EQ(placed[0].observations, 2u);
  EXPECT_EQ(placed[0].visibility, 0);
}

TEST(EdgeObjectLayer, WithoutATraversalNothingIsPlaced) {
  EdgeObjectLayer layer(EdgeObjectOptions(), Geometry);
  const std::vector<SceneObject> objects = {{58, {4, 1.5}}};
  for (uint64_t id = 1; id <= 20; ++id) {
    const Eigen::Vector2d at(0.5 * id, 0);
    layer.AddKeyframe(KeyframeAt("r1", id, at, 0));
    core::DetectionSet set;
    set.robot_id = "r1";
    set.keyframe_id = id;
    set.detections = SeenFrom(at, 0, objects);
    layer.AddDetections(set);
  }
  layer.Flush();
  EXPECT_EQ(layer.store().size(), 0u) << "a robot in no corridor edge places nothing";
}

TEST(EdgeObjectLayer, AnObjectThatIsGoneFadesAfterThePassesThatMissIt) {
  EdgeObjectOptions options;
  options.max_missed_passes = 2;
  EdgeObjectLayer layer(options, Geometry);
  uint64_t id = Drive(layer, "r1", 1, true, {{58, {4, 1.5}}});
  for (int pass = 0; pass < 3; ++pass) id = Drive(layer, "r1", id, true, {});
  layer.Flush();
  EXPECT_EQ(layer.store().size(), 0u);
}

TEST(EdgeObjectLayer, DetectionsOfAnOlderKeyframeChangeNothing) {
  EdgeObjectLayer layer(EdgeObjectOptions(), Geometry);
  layer.AddKeyframe(KeyframeAt("r1", 5, {0, 0}, 0));
  core::DetectionSet late;
  late.robot_id = "r1";
  late.keyframe_id = 3;
  late.detections = SeenFrom({0, 0}, 0, {{58, {4, 1.5}}});
  layer.AddDetections(late);
  layer.Flush();
  EXPECT_EQ(layer.store().size(), 0u);
}

}  // namespace
}  // namespace placegraph::mapping::edge_objects
