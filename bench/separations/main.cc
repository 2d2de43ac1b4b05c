// placegraph-bench-separations: edge separations (--cost localizable) after a change of the
// junction layer, on bench/localize's generated layers of 1k and 10k junctions: the full
// computation (EdgeSeparations, every edge localized both ways: the baseline, in the same run)
// against the update that localizes only the edges the change can reach (UpdateEdgeSeparations),
// both on the same changed layer and checked equal. Changes: an object added to one corridor, one
// corridor 3 m longer, one junction retyped. Last line: one JSON object, ratio = update / full.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "bench/common/elapsed.h"
#include "bench/localize/generated_junction_map.h"
#include "service/mapping/localization/edge_localizability.h"
#include "service/mapping/localization/path_localizer_options.h"
#include "service/mapping/localization/separation_update.h"

namespace placegraph::bench {
namespace {

namespace loc = mapping::localization;

struct Change {
  const char* what;
  GeneratedJunctionLayer layer;
};

std::vector<Change> ChangesOf(const GeneratedJunctionLayer& base) {
  std::vector<Change> out;
  const core::CorridorEdgeInfo& e = base.edges[base.edges.size() / 2];
  Change object{"object added", base};
  core::EdgeObject o;
  o.object_id = base.objects.size() + 1000000;
  o.edge_id = e.edge_id;
  o.reference_junction = e.from_id;
  o.class_id = 1;
  o.d_n_m = e.length_m / 2;
  object.layer.objects.push_back(o);
  out.push_back(std::move(object));
  Change longer{"corridor 3 m longer", base};
  longer.layer.edges[base.edges.size() / 3].length_m += 3.0;
  out.push_back(std::move(longer));
  Change retyped{"junction retyped", base};
  core::JunctionInfo& j = retyped.layer.junctions[base.junctions.size() / 2];
  j.type = j.type == core::JunctionType::kT ? core::JunctionType::kCross : core::JunctionType::kT;
  out.push_back(std::move(retyped));
  return out;
}

int Run(size_t max_junctions) {
  const loc::PathLocalizerOptions options;
  std::string json = "{\"bench\": \"separations\"";
  bool agreed = true;
  for (const auto& [junctions, key] : std::vector<std::pair<size_t, const char*>>{{1000, "1k"}, {10000, "10k"}}) {
    if (junctions > max_junctions) continue;
    const GeneratedJunctionLayer base = MakeJunctionLayer(junctions, 20);
    const loc::LocalizationMap was(base.junctions, base.edges, base.objects);
    const auto before = loc::EdgeSeparations(was, options);
    double full_ms = 0, update_ms = 0;
    size_t localized = 0;
    for (const Change& c : ChangesOf(base)) {
      const loc::LocalizationMap now(c.layer.junctions, c.layer.edges, c.layer.objects);
      auto start = Clock::now();
      const auto full = loc::EdgeSeparations(now, options);
      const double f = MsSince(start);
      start = Clock::now();
      size_t count = 0;
      const auto updated = loc::UpdateEdgeSeparations(was, now, before, options, &count);
      const double u = MsSince(start);
      const bool same = updated == full;
      agreed = agreed && same;
      std::printf("%6zu junctions %6zu edges, %-20s: full %9.1f ms, update %8.1f ms (%zu edges localized again)%s\n",
                  base.junctions.size(), base.edges.size(), c.what, f, u, count, same ? "" : "  DIFFERENT");
      full_ms += f;
      update_ms += u;
      localized += count;
    }
    const double n = 3;
    json += ", \"full_ms_" + std::string(key) + "\": " + std::to_string(full_ms / n) + ", \"update_ms_" + key +
            "\": " + std::to_string(update_ms / n) + ", \"edges_" + key + "\": " + std::to_string(base.edges.size()) +
            ", \"localized_again_" + key + "\": " + std::to_string(localized / n) + ", \"ratio_" + key +
            "\": " + std::to_string(update_ms / full_ms);
  }
  std::printf("%s, \"same\": %s}\n", json.c_str(), agreed ? "true" : "false");
  return agreed ? 0 : 1;
}

}  // namespace
}  // namespace placegraph::bench

int main(int argc, char** argv) {
  size_t max_junctions = 10000;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--max-junctions") {
      max_junctions = std::stoull(argv[i + 1]);
    } else {
      std::cerr << "usage: placegraph-bench-separations [--max-junctions N]\n";
      return 2;
    }
  }
  return placegraph::bench::Run(max_junctions);
}
