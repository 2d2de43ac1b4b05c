// placegraph-bench-localize: the path localizer (topological-localization-edge-weights, W of
// Eq. 1-5) on generated junction layers of 1k, 10k and 100k junctions: search time per query and,
// where it is feasible, the exhaustive enumerator on the same queries (the baseline, measured in
// the same run: ratio = enumerator / search, and whether both gave the same top-5).
// Last line: one JSON object.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "bench/localize/generated_junction_map.h"
#include "bench/localize/search_figures.h"

namespace placegraph::bench {
namespace {

struct Size {
  size_t junctions, queries, enumerator_queries;
  const char* key;
};

int Run(size_t max_junctions, size_t queries) {
  const std::vector<Size> sizes = {{1000, queries, queries / 4, "1k"},
                                   {10000, queries, queries / 20, "10k"},
                                   {100000, queries / 2, 0, "100k"}};  // the enumerator: minutes a query
  std::string json = "{\"bench\": \"localize\"";
  bool agreed = true;
  for (const Size& s : sizes) {
    if (s.junctions > max_junctions) continue;
    const SearchFigures f = MeasureSearch(MakeJunctionLayer(s.junctions, 20), s.queries, s.enumerator_queries, 7);
    std::printf("%s\n", Describe(f).c_str());
    json += JsonFields(f, s.key);
    agreed = agreed && f.same_top_k;
  }
  std::printf("%s}\n", json.c_str());
  return agreed ? 0 : 1;
}

}  // namespace
}  // namespace placegraph::bench

int main(int argc, char** argv) {
  size_t max_junctions = 100000, queries = 200;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--max-junctions") {
      max_junctions = std::stoull(argv[i + 1]);
    } else if (flag == "--queries") {
      queries = std::stoull(argv[i + 1]);
    } else {
      std::cerr << "usage: placegraph-bench-localize [--max-junctions N] [--queries N]\n";
      return 2;
    }
  }
  if (queries == 0) {
    std::cerr << "--queries must be > 0\n";
    return 2;
  }
  return placegraph::bench::Run(max_junctions, queries);
}
