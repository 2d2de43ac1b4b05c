#include "service/mapping/st360/class_counts.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

core::Detection Det(uint16_t class_id, float confidence) {
  core::Detection d;
  d.class_id = class_id;
  d.confidence = confidence;
  return d;
}

TEST(ClassCounts, CountsOneObjectPerDetectionAboveTheConfidence) {
  const ClassCounts c = ClassCounts::FromDetections({Det(56, 0.9f), Det(56, 0.8f), Det(62, 0.2f), Det(3, 0.5f)}, 0.4f);
  EXPECT_EQ(c.count(56), 2u);
  EXPECT_EQ(c.count(62), 0u);
  EXPECT_EQ(c.count(3), 1u);
  EXPECT_EQ(c.total(), 3u);
}

TEST(ClassCounts, IgnoresClassIdsBeyondTheEightyCocoClasses) {
  const ClassCounts c = ClassCounts::FromDetections({Det(80, 1.f), Det(500, 1.f)}, 0.f);
  EXPECT_TRUE(c.empty());
}

TEST(ClassCounts, MaxWithKeepsTheLargerCountPerClass) {
  ClassCounts a;
  a.Add(1, 3);
  a.Add(2, 1);
  ClassCounts b;
  b.Add(2, 4);
  b.Add(5, 1);
  a.MaxWith(b);
  EXPECT_EQ(a.count(1), 3u);
  EXPECT_EQ(a.count(2), 4u);
  EXPECT_EQ(a.count(5), 1u);
  EXPECT_EQ(a.total(), 8u);
}

TEST(ClassCounts, DenseRoundTrip) {
  std::array<uint32_t, core::kObjectClassCount> dense{};
  dense[0] = 2;
  dense[79] = 1;
  EXPECT_EQ(ClassCounts::FromDense(dense).ToDense(), dense);
  EXPECT_EQ(ClassCounts::FromDense(dense).entries().size(), 2u);
}

}  // namespace
}  // namespace placegraph::mapping::st360
