#include "client/eval/offline_mapping.h"

#include <set>
#include <utility>
#include <variant>
#include <vector>

#include "service/mapping/place_category_guesser.h"
#include "service/mapping/sample_sequencer.h"

namespace placegraph::eval {

uint64_t LivePlace(const std::map<uint64_t, core::Place>& places, uint64_t place_id) {
  // Bounded by the number of places, so a (buggy) merge cycle cannot hang the evaluation.
  for (size_t hops = 0; hops <= places.size(); ++hops) {
    auto it = places.find(place_id);
    if (it == places.end() || it->second.merged_into == 0) return place_id;
    place_id = it->second.merged_into;
  }
  return place_id;
}

MappedRun MapOffline(const EvalRun& run, mapping::PlaceSegmenterInterface& segmenter) {
  // In the run's order, as placegraphd's mapping worker feeds its segmenter (README "The map of a run").
  mapping::SampleSequencer sequencer(mapping::SampleSequencerOptions{});
  std::vector<RunSample> ordered;
  for (const RunSample& sample : run.samples) {
    for (RunSample& released : sequencer.Add(sample)) ordered.push_back(std::move(released));
  }
  for (RunSample& released : sequencer.Drain()) ordered.push_back(std::move(released));
  for (const RunSample& sample : ordered) {
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, core::Keyframe>) segmenter.AddKeyframe(s);
          if constexpr (std::is_same_v<T, core::DetectionSet>) segmenter.AddDetections(s);
          if constexpr (std::is_same_v<T, core::LoopClosure>) segmenter.AddLoopClosure(s);
          if constexpr (std::is_same_v<T, core::Scan>) segmenter.AddScan(s);
        },
        sample);
  }
  segmenter.Flush();

  MappedRun map;
  for (const core::KeyframeRef& ref : run.keyframe_order) {
    if (auto place = segmenter.PlaceOf(ref)) map.place_of[ref] = *place;
  }
  std::set<std::pair<uint64_t, uint64_t>> edges;
  for (const auto& [id, edge] : segmenter.edges()) {
    const uint64_t a = LivePlace(segmenter.places(), edge.from);
    const uint64_t b = LivePlace(segmenter.places(), edge.to);
    if (a != b) edges.insert(std::minmax(a, b));
  }
  map.edges.assign(edges.begin(), edges.end());
  // The guess placegraphd stores with each place (its mapping worker uses the same guesser).
  const mapping::PlaceCategoryGuesser guesser;
  for (const auto& [id, place] : segmenter.places()) {
    if (place.merged_into == 0) map.category_of[id] = guesser.Guess(place);
  }
  return map;
}

}  // namespace placegraph::eval
