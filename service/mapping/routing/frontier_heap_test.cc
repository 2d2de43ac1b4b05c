#include "service/mapping/routing/frontier_heap.h"

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace placegraph::mapping::routing {
namespace {

TEST(FrontierHeap, PopsInKeyOrder) {
  FrontierHeap heap;
  heap.Reserve(5);
  heap.PushOrDecrease(0, 3.0);
  heap.PushOrDecrease(1, 1.0);
  heap.PushOrDecrease(2, 2.0);
  EXPECT_EQ(heap.PopMin(), 1u);
  EXPECT_EQ(heap.PopMin(), 2u);
  EXPECT_EQ(heap.PopMin(), 0u);
  EXPECT_TRUE(heap.empty());
}

TEST(FrontierHeap, DecreaseKeyMovesANodeUpAndAHigherKeyIsIgnored) {
  FrontierHeap heap;
  heap.Reserve(3);
  heap.PushOrDecrease(0, 1.0);
  heap.PushOrDecrease(1, 5.0);
  heap.PushOrDecrease(1, 0.5);  // lower: moves first
  heap.PushOrDecrease(0, 9.0);  // higher: ignored
  EXPECT_EQ(heap.size(), 2u);
  EXPECT_DOUBLE_EQ(heap.MinKey(), 0.5);
  EXPECT_EQ(heap.PopMin(), 1u);
  EXPECT_DOUBLE_EQ(heap.MinKey(), 1.0);
}

TEST(FrontierHeap, ClearForgetsQueuedNodes) {
  FrontierHeap heap;
  heap.Reserve(2);
  heap.PushOrDecrease(0, 1.0);
  heap.Clear();
  EXPECT_FALSE(heap.Contains(0));
  heap.PushOrDecrease(0, 4.0);
  EXPECT_EQ(heap.size(), 1u);
  EXPECT_DOUBLE_EQ(heap.MinKey(), 4.0);
}

// Random pushes and decreases against a sorted reference of each node's least key.
TEST(FrontierHeap, MatchesASortedReferenceOnRandomKeys) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> key(0, 100);
  std::uniform_int_distribution<uint32_t> node(0, 199);
  FrontierHeap heap;
  heap.Reserve(200);
  std::vector<double> least(200, 1e9);
  for (int i = 0; i < 2000; ++i) {
    const uint32_t n = node(rng);
    const double k = key(rng);
    heap.PushOrDecrease(n, k);
    least[n] = std::min(least[n], k);
  }
  std::vector<double> expected;
  for (double k : least) {
    if (k < 1e9) expected.push_back(k);
  }
  std::sort(expected.begin(), expected.end());
  std::vector<double> popped;
  while (!heap.empty()) {
    popped.push_back(heap.MinKey());
    const uint32_t n = heap.PopMin();
    EXPECT_DOUBLE_EQ(popped.back(), least[n]);
  }
  EXPECT_EQ(popped, expected);
}

}  // namespace
}  // namespace placegraph::mapping::routing
