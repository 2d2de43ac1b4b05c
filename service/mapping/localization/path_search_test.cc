#include "service/mapping/localization/path_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "service/mapping/localization/localization_map_fixture.h"
#include "service/mapping/localization/path_enumerator.h"
#include "service/mapping/localization/path_observation.h"

namespace placegraph::mapping::localization {
namespace {

// A random walk of `steps` edges, starting inside its first edge or at its start, ending inside
// its last edge or at its end.
PathTravel RandomTravel(const LocalizationMap& map, std::mt19937_64& rng, int steps) {
  std::uniform_real_distribution<double> unit(0, 1);
  PathTravel t;
  t.edges.push_back(static_cast<uint32_t>(unit(rng) * map.edges().size()) % map.edges().size());
  while (static_cast<int>(t.edges.size()) < steps) {
    const auto out = map.outgoing(map.edges()[t.edges.back()].to);
    t.edges.push_back(out[static_cast<size_t>(unit(rng) * out.size()) % out.size()]);
  }
  const double first = map.edges()[t.edges.front()].length_m, last = map.edges()[t.edges.back()].length_m;
  t.start_m = unit(rng) < 0.5 ? 0 : unit(rng) * 0.8 * first;
  t.end_m = unit(rng) < 0.5 ? last : (0.2 + unit(rng) * 0.8) * last;
  if (steps == 1 && t.start_m > 0) t.end_m = last;  // a path needs a node
  return t;
}

// What a detector makes of it: lengths, turns and d_n off, objects missed and invented, types wrong.
void AddNoise(core::LocalizeRequest& r, std::mt19937_64& rng) {
  std::normal_distribution<double> metres(0, 0.8), radians(0, 0.06);
  std::uniform_real_distribution<double> unit(0, 1);
  for (core::ObservedStep& s : r.steps) {
    s.travelled_m = static_cast<float>(std::max(0.0, s.travelled_m + metres(rng)));
    s.turn_rad = static_cast<float>(s.turn_rad + radians(rng));
    if (s.junction != core::JunctionType::kNone && unit(rng) < 0.1) {
      s.junction = static_cast<core::JunctionType>(1 + static_cast<int>(unit(rng) * 4) % 4);
    }
    std::vector<core::ObservedObject> seen;
    for (core::ObservedObject o : s.objects) {
      if (unit(rng) < 0.3) continue;
      o.d_n_m = static_cast<float>(o.d_n_m + metres(rng));
      seen.push_back(o);
    }
    if (unit(rng) < 0.3) seen.push_back({static_cast<uint16_t>(1 + unit(rng) * 3), 0.f, static_cast<float>(unit(rng) * s.travelled_m), 0});
    s.objects = seen;
  }
}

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
    core::LocalizeRequest request = ObservePath(map, RandomTravel(map, rng, 1 + trial % 4));
    AddNoise(request, rng);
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
    core::LocalizeRequest request = ObservePath(map, RandomTravel(map, rng, 1 + trial % 3));
    AddNoise(request, rng);
    const ObservedPath path = MakeObservedPath(request);
    ExpectSameTopK(SearchBestPaths(map, path, 5, wide), EnumerateBestPaths(map, path, 5, wide), trial);
  }
}

TEST(SearchBestPaths, ExactObservationRanksTheTravelledPathFirst) {
  std::mt19937_64 rng(11);
  const fixture::Layer layer = fixture::RandomLayer(8, 42);
  const LocalizationMap map = layer.Map();
  for (int trial = 0; trial < 40; ++trial) {
    const PathTravel travel = RandomTravel(map, rng, 3);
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
  const PathTravel travel = RandomTravel(map, rng, 3);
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
