#include "service/mapping/st360/landmark_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "service/mapping/st360/covisibility.h"

namespace placegraph::mapping::st360 {
namespace {

std::vector<uint64_t> RandomIds(std::mt19937_64& rng, uint64_t span, size_t count) {
  std::vector<uint64_t> ids;
  std::uniform_int_distribution<uint64_t> id(0, span);
  for (size_t i = 0; i < count; ++i) ids.push_back(id(rng));
  return NormalizedLandmarkIds(std::move(ids));
}

size_t NaiveCommon(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b) {
  std::vector<uint64_t> both;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  return both.size();
}

TEST(LandmarkSet, GivesBackTheIdsItWasMadeOf) {
  const uint64_t max = std::numeric_limits<uint64_t>::max();
  for (const std::vector<uint64_t>& ids : std::vector<std::vector<uint64_t>>{
           {}, {0}, {7}, {max}, {0, max}, {max - 2, max - 1, max}, {1, 2, 3, 10, 11, 400, 70000, 70001}}) {
    const LandmarkSet set(ids);
    EXPECT_EQ(set.ids(), ids);
    EXPECT_EQ(set.size(), ids.size());
    EXPECT_EQ(set.empty(), ids.empty());
  }
}

TEST(LandmarkSet, CountsCommonIdsAsTheListsDo) {
  std::mt19937_64 rng(23);
  for (int round = 0; round < 2000; ++round) {
    // Dense spans make runs, sparse ones single ids; both mixed in one pair too.
    const uint64_t span_a = round % 3 == 0 ? 200 : 1'000'000, span_b = round % 2 == 0 ? 300 : 5'000;
    const std::vector<uint64_t> a = RandomIds(rng, span_a, 1 + round % 150);
    const std::vector<uint64_t> b = RandomIds(rng, span_b, round % 90);
    EXPECT_EQ(LandmarkSet::CommonCount(LandmarkSet(a), LandmarkSet(b)), NaiveCommon(a, b)) << "round " << round;
    EXPECT_EQ(LandmarkSet(a).ids(), a);
  }
}

TEST(LandmarkSet, KeepsARunOfConsecutiveIdsInAFewBytes) {
  std::vector<uint64_t> ids;
  for (uint64_t id = 1'000'000; id < 1'000'120; ++id) ids.push_back(id);
  const LandmarkSet set(ids);
  EXPECT_LE(set.encoded_bytes(), 5u);  // 120 ids of 8 bytes each as one run
  ids.push_back(5'000'000);
  EXPECT_LE(LandmarkSet(ids).encoded_bytes(), 9u);
}

TEST(LandmarkSet, KeepsScatteredIdsInAFewBytesEach) {
  std::mt19937_64 rng(5);
  const std::vector<uint64_t> ids = RandomIds(rng, 10'000'000, 200);
  // Gaps of ~50,000 take 3 bytes and a run length 1: 4 bytes an id instead of 8.
  EXPECT_LE(LandmarkSet(ids).encoded_bytes(), 4 * ids.size());
}

TEST(LandmarkSet, ReleaseEmptiesIt) {
  LandmarkSet set(std::vector<uint64_t>{1, 2, 3});
  set.Release();
  EXPECT_TRUE(set.empty());
  EXPECT_EQ(set.encoded_bytes(), 0u);
  EXPECT_TRUE(set.ids().empty());
  EXPECT_EQ(LandmarkSet::CommonCount(set, LandmarkSet(std::vector<uint64_t>{1})), 0u);
}

}  // namespace
}  // namespace placegraph::mapping::st360
