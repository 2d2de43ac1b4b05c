#include "service/mapping/place_category_layer.h"

#include <gtest/gtest.h>

namespace placegraph::mapping {
namespace {

const std::vector<std::string> kNames = {"office", "corridor", "kitchen"};

std::vector<float> Peaked(size_t peak, float mass = 0.6f) {
  std::vector<float> v(kNames.size(), (1.f - mass) / 2.f);
  v[peak] = mass;
  return v;
}

TEST(PlaceCategoryLayer, PlaceWithoutVectorsHasNoLabel) {
  PlaceCategoryLayer layer(kNames, {});
  EXPECT_FALSE(layer.LabelOf(1, {{"r1", 1}}).has_value());
}

TEST(PlaceCategoryLayer, LabelIsTheFilteredMajorityAndCountsItsVectors) {
  PlaceCategoryLayer layer(kNames, {});
  std::vector<core::KeyframeRef> keyframes;
  for (uint64_t id = 1; id <= 5; ++id) {
    keyframes.push_back({"r1", id});
    layer.Add(keyframes.back(), static_cast<int64_t>(id), Peaked(id == 5 ? 1 : 2));  // the last frame misclassified
  }
  std::optional<PlaceCategoryLayer::Label> label = layer.LabelOf(1, keyframes);
  ASSERT_TRUE(label.has_value());
  EXPECT_EQ(label->category, "kitchen") << "maximum likelihood on the last frame would say corridor";
  EXPECT_EQ(label->vectors, 5u);
  EXPECT_GT(label->probability, 0.5);
}

TEST(PlaceCategoryLayer, ArrivalOrderDoesNotChangeTheLabel) {
  PlaceCategoryLayer forward(kNames, {}), backward(kNames, {});
  std::vector<core::KeyframeRef> keyframes;
  for (uint64_t id = 1; id <= 6; ++id) keyframes.push_back({"r1", id});
  const auto vector_of = [](uint64_t id) { return Peaked(id <= 3 ? 0 : 1, 0.55f); };
  for (uint64_t id = 1; id <= 6; ++id) forward.Add({"r1", id}, static_cast<int64_t>(id), vector_of(id));
  for (uint64_t id = 6; id >= 1; --id) {
    backward.Add({"r1", id}, static_cast<int64_t>(id), vector_of(id));
    backward.LabelOf(1, keyframes);  // a label asked for between arrivals
  }
  EXPECT_DOUBLE_EQ(forward.LabelOf(1, keyframes)->probability, backward.LabelOf(1, keyframes)->probability);
  EXPECT_EQ(forward.LabelOf(1, keyframes)->category, "corridor") << "the newest frames win with a Markov prior";
}

TEST(PlaceCategoryLayer, FirstVectorOfAKeyframeStands) {
  PlaceCategoryLayer layer(kNames, {});
  EXPECT_TRUE(layer.Add({"r1", 1}, 1, Peaked(0, 0.9f)));
  EXPECT_FALSE(layer.Add({"r1", 1}, 1, Peaked(2, 0.9f)));
  EXPECT_EQ(layer.LabelOf(1, {{"r1", 1}})->category, "office");
}

// A merged place's label is the one a place holding all its keyframes from the start would have:
// it does not depend on which place the vectors were filtered in first, nor on their arrival.
TEST(PlaceCategoryLayer, MergedPlaceMatchesOneFilteredFromTheStart) {
  PlaceCategoryLayer incremental(kNames, {}), whole(kNames, {});
  std::vector<core::KeyframeRef> a, b, all;
  for (uint64_t id = 1; id <= 8; ++id) {
    const core::KeyframeRef k{"r1", id};
    const std::vector<float> v = Peaked(id % 3 == 0 ? 0 : 1, 0.5f + 0.05f * static_cast<float>(id % 4));
    incremental.Add(k, static_cast<int64_t>(id), v);
    whole.Add(k, static_cast<int64_t>(id), v);
    (id % 2 ? a : b).push_back(k);
    all.push_back(k);
    incremental.LabelOf(1, a);
    incremental.LabelOf(2, b);
  }
  std::vector<core::KeyframeRef> merged = a;
  merged.insert(merged.end(), b.begin(), b.end());  // keyframes in merge order, not taken order
  const auto got = incremental.LabelOf(1, merged);
  const auto want = whole.LabelOf(7, all);
  ASSERT_TRUE(got && want);
  EXPECT_EQ(got->category, want->category);
  EXPECT_DOUBLE_EQ(got->probability, want->probability);
  EXPECT_EQ(got->vectors, 8u);
}

}  // namespace
}  // namespace placegraph::mapping
