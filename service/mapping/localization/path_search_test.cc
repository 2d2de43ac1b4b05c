#include "service/mapping/localization/path_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "service/mapping/localization/localization_map_fixture.h"
#include "service/mapping/localization/observation_noise.h"
#include "service/mapping/localization/path_enumerator.h"
#include "service/mapping/localization/path_observation.h"

namespace placegraph::mapping::localization {
namespace {

void ExpectSameTopK(const std::vector<RankedPath>& search, const std::vector<RankedPath>& reference, int trial) {
  ASSERT_EQ(search.size(), reference.size()) << "trial " << trial;
  for (size_t i = 0; i < search.size(); ++i) {
    EXPECT_EQ(search[i].edges, reference[i].edges) << "trial " << trial << " rank " << i;
    EXPECT_NEAR(search[i].weight, reference[i].weight, 1e-9) << "trial " << trial << " rank " << i;
  }
}

TEST(SearchBestPaths, SameTopKAsTheEnumeratorOnRandomSmallMaps) {
  std::mt19937_64 rng(2026);
  for (int trial = 0; trial < 300; ++trial) {
    const fixture::Layer layer = fixture::RandomLayer(3 + trial % 3, 1000 + trial);
    const LocalizationMap map = layer.Map();
    if (map.edges().empty()) continue;
    core::LocalizeRequest request = ObservePath(map, RandomTravel(map, 1 + trial % 4, rng));
    AddObservationNoise(request, {}, rng);
    const ObservedPath path = MakeObservedPath(request);
    const size_t k = std::vector<size_t>{1, 3, 5, 20}[trial % 4];
    ExpectSameTopK(SearchBestPaths(map, path, k, {}), EnumerateBestPaths(map, path, k, {}), trial);
  }
}

TEST(SearchBestPaths, SameTopKWithEveryGateWide) {
  // Wide gates let almost every path through: the bound, not the gates, must do the pruning.
  PathLocalizerOptions wide;
  wide.turn_gate_rad = 3.14159;
  wide.length_gate_m = 100;
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const fixture::Layer layer = fixture::RandomLayer(3, 5000 + trial);
    const LocalizationMap map = layer.Map();
    if (map.edges().empty()) continue;
    core::LocalizeRequest request = ObservePath(map, RandomTravel(map, 1 + trial % 3, rng));
    AddObservationNoise(request, {}, rng);
    const ObservedPath path = MakeObservedPath(request);
    ExpectSameTopK(SearchBestPaths(map, path, 5, wide), EnumerateBestPaths(map, path, 5, wide), trial);
  }
}

TEST(SearchBestPaths, SameTopKWithThePapersOptions) {
  const PathLocalizerOptions paper = PathLocalizerOptions::Paper();  // no length gate
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 60; ++trial) {
    const fixture::Layer layer = fixture::RandomLayer(3 + trial % 2, 7000 + trial);
    const LocalizationMap map = layer.Map();
    if (map.edges().empty()) continue;
    core::LocalizeRequest request = ObservePath(map, RandomTravel(map, 1 + trial % 4, rng));
    AddObservationNoise(request, {}, rng);
    const ObservedPath path = MakeObservedPath(request);
    ExpectSameTopK(SearchBestPaths(map, path, 3, paper), EnumerateBestPaths(map, path, 3, paper), trial);
  }
}

TEST(SearchBestPaths, ExactObservationRanksTheTravelledPathFirst) {
  std::mt19937_64 rng(11);
  const fixture::Layer layer = fixture::RandomLayer(8, 42);
  const LocalizationMap map = layer.Map();
  for (int trial = 0; trial < 40; ++trial) {
    const PathTravel travel = RandomTravel(map, 3, rng);
    const auto best = SearchBestPaths(map, MakeObservedPath(ObservePath(map, travel)), 3, {});
    ASSERT_FALSE(best.empty());
    EXPECT_EQ(best[0].edges, travel.edges) << "trial " << trial;
    EXPECT_GT(best[0].weight, 0.999);
  }
}

TEST(SearchBestPaths, EvaluatesAFractionOfALargeMap) {
  std::mt19937_64 rng(3);
  const fixture::Layer layer = fixture::RandomLayer(40, 9);  // 1,600 junctions
  const LocalizationMap map = layer.Map();
  const PathTravel travel = RandomTravel(map, 3, rng);
  core::LocalizeRequest request = ObservePath(map, travel);
  PathSearchStats stats;
  SearchBestPaths(map, MakeObservedPath(request), 5, {}, &stats);
  // Nearly every edge fits the first segment's length on this grid; the bound leaves most unread.
  EXPECT_GT(stats.candidates, map.edges().size() / 2);
  EXPECT_LT(stats.evaluated, stats.candidates / 2);
  EXPECT_LT(stats.completed, 100u);
}

}  // namespace
}  // namespace placegraph::mapping::localization
