#include "bench/localize/search_figures.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "bench/common/elapsed.h"
#include "bench/common/median.h"
#include "service/mapping/localization/localization_map.h"
#include "service/mapping/localization/observation_noise.h"
#include "service/mapping/localization/path_enumerator.h"
#include "service/mapping/localization/path_localizer_options.h"
#include "service/mapping/localization/path_observation.h"
#include "service/mapping/localization/path_search.h"

namespace placegraph::bench {
namespace {

namespace loc = mapping::localization;


// The machine is shared: a query's time is the fastest of a few runs, so that a preemption of the
// process is not taken for the search's cost.
template <typename Run>
double FastestOf(Run run, int runs = 3) {
  double best = 1e300;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    run();
    best = std::min(best, MsSince(start));
  }
  return best;
}

bool SameTopK(const std::vector<loc::RankedPath>& a, const std::vector<loc::RankedPath>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].edges != b[i].edges || std::abs(a[i].weight - b[i].weight) > 1e-9) return false;
  }
  return true;
}

}  // namespace

SearchFigures MeasureSearch(const GeneratedJunctionLayer& layer, size_t queries, size_t enumerator_queries, uint64_t seed) {
  SearchFigures f;
  const auto map = loc::BuildLocalizationMap(layer.junctions, layer.edges, layer.objects);
  f.junctions = loc::JunctionCount(*map);
  f.edges = layer.edges.size();
  f.objects = layer.objects.size();
  f.queries = queries;
  const loc::PathLocalizerOptions options;
  loc::ObservationNoise noise;
  noise.classes = kGeneratedObjectClasses;
  std::mt19937_64 rng(seed);
  std::vector<std::vector<uint32_t>> truth;
  std::vector<core::LocalizeRequest> requests;
  for (size_t q = 0; q < queries; ++q) {
    const loc::PathTravel travel = loc::RandomTravel(*map, 1 + static_cast<int>(q % 4), rng);
    core::LocalizeRequest r = loc::ObservePath(*map, travel);
    loc::AddObservationNoise(r, noise, rng);
    r.max_hypotheses = 5;
    truth.push_back(travel.edges);
    requests.push_back(std::move(r));
  }
  size_t first = 0, in_three = 0, first_by_steps[4] = {}, queries_by_steps[4] = {};
  for (size_t q = 0; q < queries; ++q) {
    core::LocalizeReply reply;
    f.search_each_ms.push_back(FastestOf([&] { reply = loc::LocalizePath(*map, requests[q], options); }));
    const std::vector<uint64_t> ids = loc::JunctionIds(*map, truth[q]);
    ++queries_by_steps[requests[q].steps.size() - 1];
    for (size_t i = 0; i < reply.hypotheses.size() && i < 3; ++i) {
      if (reply.hypotheses[i].junction_ids != ids) continue;
      first += i == 0;
      first_by_steps[requests[q].steps.size() - 1] += i == 0;
      ++in_three;
      break;
    }
  }
  f.search_mean_ms = 0;
  for (double ms : f.search_each_ms) f.search_mean_ms += ms / queries;
  f.search_p50_ms = Median(f.search_each_ms);
  f.search_p99_ms = Percentile(f.search_each_ms, 0.99);
  f.top1 = static_cast<double>(first) / queries;
  f.top3 = static_cast<double>(in_three) / queries;
  for (int s = 0; s < 4; ++s) {
    f.top1_by_steps[s] = queries_by_steps[s] ? static_cast<double>(first_by_steps[s]) / queries_by_steps[s] : 0;
  }
  // The enumerator and the search on the same observed paths, each timed alone.
  f.enumerated = std::min(enumerator_queries, queries);
  if (f.enumerated > 0) {
    double enumerator_ms = 0, search_ms = 0;
    for (size_t q = 0; q < f.enumerated; ++q) {
      const loc::ObservedPath path = loc::MakeObservedPath(requests[q]);
      std::vector<loc::RankedPath> searched, enumerated;
      search_ms += FastestOf([&] { searched = loc::SearchBestPaths(*map, path, 5, options); });
      enumerator_ms += FastestOf([&] { enumerated = loc::EnumerateBestPaths(*map, path, 5, options); });
      f.same_top_k = f.same_top_k && SameTopK(searched, enumerated);
    }
    f.enumerator_mean_ms = enumerator_ms / f.enumerated;
    f.search_mean_on_enumerated_ms = search_ms / f.enumerated;
  }
  return f;
}

std::string Describe(const SearchFigures& f) {
  char text[512];
  int n = std::snprintf(text, sizeof text,
                        "%7zu junctions %7zu edges %7zu objects: search mean %.3f p50 %.3f p99 %.3f ms (%zu queries), "
                        "top-1 %.3f top-3 %.3f (top-1 by segments: %.2f %.2f %.2f %.2f)",
                        f.junctions, f.edges, f.objects, f.search_mean_ms, f.search_p50_ms, f.search_p99_ms, f.queries,
                        f.top1, f.top3, f.top1_by_steps[0], f.top1_by_steps[1], f.top1_by_steps[2], f.top1_by_steps[3]);
  if (f.enumerated > 0) {
    std::snprintf(text + n, sizeof text - n, "; enumerator %.3f ms vs search %.3f ms on %zu queries (speed-up %.1fx, %s)",
                  f.enumerator_mean_ms, f.search_mean_on_enumerated_ms, f.enumerated,
                  f.enumerator_mean_ms / f.search_mean_on_enumerated_ms, f.same_top_k ? "same top-5" : "TOP-5 DIFFERS");
  }
  return text;
}

std::string JsonFields(const SearchFigures& f, const std::string& s) {
  char text[768];
  int n = std::snprintf(text, sizeof text,
                        ", \"junctions_%s\": %zu, \"queries_%s\": %zu, \"search_mean_ms_%s\": %.4f, \"search_p50_ms_%s\": %.4f, "
                        "\"search_p99_ms_%s\": %.4f, \"top1_%s\": %.3f, \"top3_%s\": %.3f",
                        s.c_str(), f.junctions, s.c_str(), f.queries, s.c_str(), f.search_mean_ms, s.c_str(), f.search_p50_ms,
                        s.c_str(), f.search_p99_ms, s.c_str(), f.top1, s.c_str(), f.top3);
  if (f.enumerated > 0) {
    std::snprintf(text + n, sizeof text - n,
                  ", \"enumerated_%s\": %zu, \"enumerator_mean_ms_%s\": %.4f, \"ratio_enumerator_to_search_%s\": %.2f, "
                  "\"same_top_k_%s\": %s",
                  s.c_str(), f.enumerated, s.c_str(), f.enumerator_mean_ms, s.c_str(),
                  f.enumerator_mean_ms / f.search_mean_on_enumerated_ms, s.c_str(), f.same_top_k ? "true" : "false");
  }
  return text;
}

}  // namespace placegraph::bench
