// Names what a person would call a place (kitchen, washroom, office, ...) from the objects seen
// in it and its shape. The mapping worker fills core::Place::category with it as places change.
#ifndef PLACEGRAPH_SERVICE_MAPPING_PLACE_CATEGORY_GUESSER_H_
#define PLACEGRAPH_SERVICE_MAPPING_PLACE_CATEGORY_GUESSER_H_

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "service/core/place_graph.h"
#include "service/core/status.h"

namespace placegraph::mapping {

struct PlaceCategoryOptions {
  double corridor_min_length_m = 8.0;    // a corridor's keyframes span at least this length
  double corridor_min_elongation = 4.0;  // and this many times their width
  // Keyframes spanning this are a corridor network, any shape, whatever it saw through its doors;
  // only hall evidence of corridor_override_evidence makes it a hall.
  double network_min_length_m = 15.0;
  // A corridor's shape (shorter than a network) yields to object evidence this strong (a long
  // kitchen is a kitchen).
  double corridor_override_evidence = 6.0;
  double min_evidence = 1.0;  // below this (summed weights) the guess is "" (unknown)
  int count_cap = 3;          // a class counts at most this many times: ten chairs are not ten cues
  int min_cue_classes = 1;    // a category needs cues of this many different classes
  int min_sightings = 2;      // a class is a cue once this many of the place's keyframes saw it

  // Names the broken rule: lengths, elongation and evidence > 0 (elongation >= 1), cap and
  // cue classes >= 1, sightings >= 1.
  Status Validate() const;
};

class PlaceCategoryGuesser {
 public:
  // The vocabulary, in tie-break order.
  static const std::vector<std::string_view>& Categories();

  // `options` must validate (asserted).
  explicit PlaceCategoryGuesser(const PlaceCategoryOptions& options = {});

  // The category with the most evidence, or "" when no category has min_evidence.
  std::string Guess(const core::Place& place) const;

 private:
  using Weights = std::array<double, core::kObjectClassCount>;  // evidence per class count
  PlaceCategoryOptions options_;
  std::vector<Weights> weights_;  // parallel to Categories()
};

}  // namespace placegraph::mapping

#endif  // PLACEGRAPH_SERVICE_MAPPING_PLACE_CATEGORY_GUESSER_H_
