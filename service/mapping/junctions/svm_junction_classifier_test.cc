#include "service/mapping/junctions/svm_junction_classifier.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "service/mapping/junctions/svm_signatures_test_data.h"

namespace placegraph::mapping::junctions {
namespace {

using testing::TypeSignatures;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "svm_test_XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

ScanSignatureOptions Bins(int n) {
  ScanSignatureOptions o;
  o.num_bins = n;
  return o;
}

TEST(SvmJunctionClassifier, ClassifiesHeldOutSignaturesOfEachType) {
  auto model = SvmJunctionClassifier::Train(TypeSignatures(30, 50, 1), Bins(50), SvmParameters{});
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  for (const LabelledSignature& s : TypeSignatures(10, 50, 2)) {
    Result<core::JunctionType> type = (*model)->ClassifySignature(s.signature);
    ASSERT_TRUE(type.ok());
    EXPECT_EQ(*type, s.type);
  }
  EXPECT_GT((*model)->support_vector_count(), 0);
}

TEST(SvmJunctionClassifier, SavedAndReloadedModelGivesTheSamePredictions) {
  ScanSignatureOptions signature = Bins(20);
  signature.min_quality = 15.0;
  auto model = SvmJunctionClassifier::Train(TypeSignatures(20, 20, 3), signature, SvmParameters{10.0, 0.5});
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  TempDir dir;
  for (const char* name : {"model.yml.gz", "model.yml"}) {
    const auto path = dir.path() / name;
    ASSERT_TRUE((*model)->Save(path).ok());
    auto loaded = SvmJunctionClassifier::Load(path);
    ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
    EXPECT_EQ((*loaded)->signature_options().num_bins, 20);
    EXPECT_EQ((*loaded)->signature_options().min_quality, 15.0);
    EXPECT_EQ((*loaded)->parameters().c, 10.0);
    EXPECT_EQ((*loaded)->parameters().gamma, 0.5);
    EXPECT_EQ((*loaded)->support_vector_count(), (*model)->support_vector_count());
    // Noisier than the training set, so some predictions sit near the decision boundaries.
    std::mt19937_64 rng(4);
    std::normal_distribution<float> noise(0.f, 0.15f);
    for (LabelledSignature s : TypeSignatures(10, 20, 5)) {
      for (float& d : s.signature) d += noise(rng);
      EXPECT_EQ(*(*loaded)->ClassifySignature(s.signature), *(*model)->ClassifySignature(s.signature));
    }
  }
}

TEST(SvmJunctionClassifier, ClassifyTakesAScan) {
  auto model = SvmJunctionClassifier::Train(TypeSignatures(30, 50, 1), Bins(50), SvmParameters{});
  ASSERT_TRUE(model.ok());
  // A dead end: side walls 1 m away, the end wall 2 m ahead.
  core::Scan scan;
  scan.angle_min_rad = static_cast<float>(-std::numbers::pi / 2);
  scan.angle_increment_rad = static_cast<float>(std::numbers::pi / 180);
  scan.range_max_m = 12.f;
  for (int deg = -90; deg <= 90; ++deg) {
    const double a = deg * std::numbers::pi / 180;
    scan.ranges_m.push_back(static_cast<float>(std::abs(deg) < 25 ? 2.0 : 1.0 / std::max(0.05, std::abs(std::sin(a)))));
  }
  Result<core::JunctionType> type = (*model)->Classify(scan);
  ASSERT_TRUE(type.ok()) << type.status().ToString();
  EXPECT_EQ(*type, core::JunctionType::kEnd);
  scan.ranges_m.assign(scan.ranges_m.size(), -1.f);
  EXPECT_EQ((*model)->Classify(scan).status().code(), ErrorCode::kInvalidArgument);
}

TEST(SvmJunctionClassifier, WrongSignatureLengthIsInvalidArgument) {
  auto model = SvmJunctionClassifier::Train(TypeSignatures(10, 50, 1), Bins(50), SvmParameters{});
  ASSERT_TRUE(model.ok());
  EXPECT_EQ((*model)->ClassifySignature(std::vector<float>(49, 0.5f)).status().code(), ErrorCode::kInvalidArgument);
}

TEST(SvmJunctionClassifier, TrainingRefusesBadSamples) {
  std::vector<LabelledSignature> one_class = TypeSignatures(5, 50, 1);
  one_class.resize(5);  // NONE only
  EXPECT_EQ(SvmJunctionClassifier::Train(one_class, Bins(50), {}).status().code(), ErrorCode::kInvalidArgument);
  std::vector<LabelledSignature> short_sample = TypeSignatures(5, 50, 1);
  short_sample[3].signature.pop_back();
  EXPECT_EQ(SvmJunctionClassifier::Train(short_sample, Bins(50), {}).status().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(SvmJunctionClassifier::Train(TypeSignatures(5, 50, 1), Bins(50), SvmParameters{-1.0, 1.0}).status().code(),
            ErrorCode::kInvalidArgument);
}

TEST(SvmJunctionClassifier, LoadingAMissingOrForeignFileFails) {
  TempDir dir;
  EXPECT_EQ(SvmJunctionClassifier::Load(dir.path() / "none.yml").status().code(), ErrorCode::kNotFound);
  const auto foreign = dir.path() / "foreign.yml";
  std::ofstream(foreign) << "%YAML:1.0\n---\nanswer: 42\n";
  EXPECT_EQ(SvmJunctionClassifier::Load(foreign).status().code(), ErrorCode::kInvalidArgument);
  const auto garbage = dir.path() / "garbage.yml";
  std::ofstream(garbage) << "\x01\x02 not yaml {{{";
  EXPECT_EQ(SvmJunctionClassifier::Load(garbage).status().code(), ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace placegraph::mapping::junctions
