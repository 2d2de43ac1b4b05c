#include "service/mapping/localization/separation_update.h"

#include <algorithm>
#include <vector>

#include "service/mapping/localization/edge_localizability.h"
#include "service/mapping/localization/observed_path.h"
#include "service/mapping/localization/step_evaluation.h"

namespace placegraph::mapping::localization {
namespace {

// What a one-step localization reads of stored edge `d` (directed edges d and d + 1).
struct EdgeSignature {
  uint64_t from_id = 0, to_id = 0;
  core::JunctionType from_type = core::JunctionType::kNone, to_type = core::JunctionType::kNone;
  double length_m = 0;
  std::vector<PlacedObject> forward, backward;
  bool operator==(const EdgeSignature&) const = default;
};

EdgeSignature SignatureOf(const LocalizationMap& map, uint32_t d) {
  const DirectedEdge& e = map.edges()[d];
  const auto objects = [&](uint32_t directed) {
    const auto span = map.objects(directed);
    return std::vector<PlacedObject>(span.begin(), span.end());
  };
  return {map.junctions()[e.from].id, map.junctions()[e.to].id, map.type_at(e.from), map.type_at(e.to),
          e.length_m, objects(d), objects(Reverse(d))};
}

// Stored edge id -> its forward directed edge.
std::unordered_map<uint64_t, uint32_t> ForwardEdges(const LocalizationMap& map) {
  std::unordered_map<uint64_t, uint32_t> out;
  for (uint32_t d = 0; d < map.edges().size(); d += 2) out.emplace(map.edges()[d].edge_id, d);
  return out;
}

}  // namespace

std::unordered_map<uint64_t, double> UpdateEdgeSeparations(const LocalizationMap& was, const LocalizationMap& now,
                                                           const std::unordered_map<uint64_t, double>& before,
                                                           const PathLocalizerOptions& options, size_t* localized) {
  const std::unordered_map<uint64_t, uint32_t> was_edges = ForwardEdges(was), now_edges = ForwardEdges(now);
  std::vector<uint64_t> changed;
  std::vector<double> changed_lengths;  // the old and new lengths of the changed edges
  for (const auto& [id, d] : now_edges) {
    auto old = was_edges.find(id);
    if (old != was_edges.end() && SignatureOf(was, old->second) == SignatureOf(now, d)) continue;
    changed.push_back(id);
    changed_lengths.push_back(now.edges()[d].length_m);
    if (old != was_edges.end()) changed_lengths.push_back(was.edges()[old->second].length_m);
  }
  for (const auto& [id, d] : was_edges) {
    if (!now_edges.count(id)) changed_lengths.push_back(was.edges()[d].length_m);
  }
  std::sort(changed.begin(), changed.end());
  std::unordered_map<uint64_t, double> out;
  size_t count = 0;
  for (const auto& [id, d] : now_edges) {
    bool again = std::binary_search(changed.begin(), changed.end(), id) || !before.count(id);
    // The traversal TraversalSeparation observes, whose length gate picks the candidates.
    ObservedSegment traversal;
    traversal.kind = SegmentKind::kFull;
    traversal.travelled_m = static_cast<float>(now.edges()[d].length_m);
    for (size_t i = 0; !again && i < changed_lengths.size(); ++i) again = LengthFits(traversal, changed_lengths[i], options);
    if (!again) {
      out[id] = before.at(id);
      continue;
    }
    ++count;
    out[id] = std::min(TraversalSeparation(now, d, options), TraversalSeparation(now, Reverse(d), options));
  }
  if (localized) *localized = count;
  return out;
}

}  // namespace placegraph::mapping::localization
