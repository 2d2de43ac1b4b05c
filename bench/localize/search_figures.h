// bench/localize's search figures: on one generated junction layer, the path search's time per
// query, the exhaustive enumerator's on the same queries where it is feasible (the speed-up),
// whether both gave the same top-k, and how often the travelled path ranked first.
#ifndef PLACEGRAPH_BENCH_LOCALIZE_SEARCH_FIGURES_H_
#define PLACEGRAPH_BENCH_LOCALIZE_SEARCH_FIGURES_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bench/localize/generated_junction_map.h"

namespace placegraph::bench {

struct SearchFigures {
  size_t junctions = 0, edges = 0, objects = 0;
  size_t queries = 0;
  double search_mean_ms = 0, search_p50_ms = 0, search_p99_ms = 0;
  size_t enumerated = 0;           // queries the enumerator also answered
  double enumerator_mean_ms = -1;  // on those; -1: not run
  double search_mean_on_enumerated_ms = -1;
  bool same_top_k = true;          // search and enumerator agreed on every enumerated query
  double top1 = 0, top3 = 0;       // the travelled path first / in the first three
  double top1_by_steps[4] = {};    // top1 of the queries of 1, 2, 3 and 4 segments
  std::vector<double> search_each_ms;
};

// `queries` random walks of 1-4 corridors with detector noise (30 % objects missed, 10 % false
// positives), top-5; the enumerator on the first `enumerator_queries` of them.
SearchFigures MeasureSearch(const GeneratedJunctionLayer& layer, size_t queries, size_t enumerator_queries, uint64_t seed);

// One line for people.
std::string Describe(const SearchFigures& f);
// `"key_<suffix>": value` pairs for the JSON line, each after a ", ".
std::string JsonFields(const SearchFigures& f, const std::string& suffix);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_LOCALIZE_SEARCH_FIGURES_H_
