#include "service/mapping/edge_objects/svm_track_association.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "service/mapping/edge_objects/test_scene.h"

namespace placegraph::mapping::edge_objects {
namespace {

// Pairings of a drive along x past objects: each detection with every same-class detection of the
// next keyframe, labelled by whether both are the same object.
std::vector<LabelledPairing> DrivePairings(const std::vector<testing::SceneObject>& objects) {
  std::vector<LabelledPairing> out;
  for (int k = 0; k + 1 < 20; ++k) {
    const Eigen::Vector2d a(0.5 * k, 0), b(0.5 * (k + 1), 0);
    KeyframeMotion motion;
    motion.distance_m = 0.5;
    for (size_t i = 0; i < objects.size(); ++i) {
      for (size_t j = 0; j < objects.size(); ++j) {
        const auto da = testing::SeenFrom(a, 0, {objects[i]});
        const auto db = testing::SeenFrom(b, 0, {objects[j]});
        if (da.empty() || db.empty()) continue;
        out.push_back({MakeTrackingVector(motion, da[0], db[0], Eigen::Vector2d::Zero()), i == j});
      }
    }
  }
  return out;
}

const std::vector<testing::SceneObject> kObjects = {
    {1, {5, 1.5}}, {1, {6, -1.5}}, {1, {8, 2}}, {1, {9.5, -1}}, {1, {4, 0.5}}, {1, {7, 3}}};

TEST(SvmTrackAssociation, LearnsToTellOneObjectFromTwo) {
  const std::vector<LabelledPairing> training = DrivePairings(kObjects);
  auto svm = SvmTrackAssociation::Train(training, TrackSvmParameters(), EdgeObjectOptions());
  ASSERT_TRUE(svm.ok()) << svm.status().ToString();
  size_t right = 0;
  for (const LabelledPairing& p : training) right += (*svm)->Accepts(p.r) == p.same_object;
  EXPECT_GT(static_cast<double>(right) / training.size(), 0.9);
}

TEST(SvmTrackAssociation, ASavedModelLoadsAndDecidesAlike) {
  const std::vector<LabelledPairing> training = DrivePairings(kObjects);
  auto svm = SvmTrackAssociation::Train(training, TrackSvmParameters(), EdgeObjectOptions());
  ASSERT_TRUE(svm.ok());
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "track-svm-test.yml.gz";
  ASSERT_TRUE((*svm)->Save(path).ok());
  auto loaded = SvmTrackAssociation::Load(path, EdgeObjectOptions());
  std::filesystem::remove(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  for (const LabelledPairing& p : training) EXPECT_EQ((*loaded)->Accepts(p.r), (*svm)->Accepts(p.r));
}

TEST(SvmTrackAssociation, AMissingModelFileIsNotFound) {
  EXPECT_EQ(SvmTrackAssociation::Load("/nonexistent/track.yml.gz", EdgeObjectOptions()).status().code(),
            ErrorCode::kNotFound);
}

TEST(SvmTrackAssociation, OneLabelCannotTrain) {
  std::vector<LabelledPairing> training = DrivePairings(kObjects);
  std::erase_if(training, [](const LabelledPairing& p) { return p.same_object; });
  EXPECT_EQ(SvmTrackAssociation::Train(training, TrackSvmParameters(), EdgeObjectOptions()).status().code(),
            ErrorCode::kInvalidArgument);
}

TEST(TrackSvmParameters, ANonPositiveGammaIsRefusedByName) {
  TrackSvmParameters p;
  p.gamma = 0;
  EXPECT_NE(p.Validate().message().find("gamma"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::mapping::edge_objects
