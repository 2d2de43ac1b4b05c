// Which detected object of a travelled segment corresponds to which annotated object of a map
// edge (topological-localization-edge-weights §3.3: d_o is only counted for such pairs).
//
// How pairs are chosen: only objects of one class are paired, and only with annotated objects of
// the edge visible in the travelled direction (the caller passes those, in the travelled frame).
// Among all such matchings with |Δd_n| <= the gate for every pair, the one chosen maximises the
// edge's object product Π f_i e^{-γ1 d_o} of Eq. 1/3, i.e. it minimises
//   γ1 Σ_pairs |Δd_n| + ln(1/f_i) · N_C,
// an assignment minimising the total |Δd_n| where each object left alone costs ln(1/f_i)/γ1 m
// (44.6 m at the defaults, so every pair inside the 15 m gate is worth making). On a line the
// best matching never crosses, so a dynamic programme over each class's objects sorted by d_n
// finds it exactly in O(m n). d_e is not used (the paper does not use it either).
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBJECT_CORRESPONDENCE_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBJECT_CORRESPONDENCE_H_

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace placegraph::mapping::localization {

// An object as the correspondence sees it: its class and its distance along the travelled edge.
struct PlacedObject {
  uint16_t class_id = 0;
  double d_n_m = 0;
  bool operator==(const PlacedObject&) const = default;
};

// Sorts by class, then d_n: the order FindCorrespondence expects.
void SortForCorrespondence(std::vector<PlacedObject>& objects);

struct CorrespondenceParams {
  double gamma1 = 0.005;  // γ1 (1/m)
  double f_i = 0.8;       // factor per object without correspondence
  double gate_m = 15.0;   // pairs farther apart are never made
  // Only annotated objects with window_lo_m <= d_n <= window_hi_m (edge frame) take part: on an
  // edge travelled in part, the objects of the part travelled.
  double window_lo_m = -std::numeric_limits<double>::infinity();
  double window_hi_m = std::numeric_limits<double>::infinity();
  // Subtracted from an annotated d_n before comparing: where the detected frame's 0 lies on the
  // edge (the robot's start, when it started inside the edge).
  double annotated_shift_m = 0;
};

struct ObjectCorrespondence {
  std::vector<double> d_o;  // |Δd_n| of each pair, class by class, in d_n order
  double sum_d_o = 0;
  uint32_t unmatched = 0;   // N_C: objects, annotated (in the window) or detected, without a pair
};

// Both spans sorted as SortForCorrespondence sorts. `with_pairs` false leaves d_o empty (the
// search needs only the sum and the count).
ObjectCorrespondence FindCorrespondence(std::span<const PlacedObject> annotated, std::span<const PlacedObject> detected,
                                        const CorrespondenceParams& params, bool with_pairs = true);

// A lower bound of FindCorrespondence(...).unmatched in O(m + n): per class, the objects one side
// has more of than the other (each pair takes one of each). The path search's bounds use it.
uint32_t MinimumUnmatched(std::span<const PlacedObject> annotated, std::span<const PlacedObject> detected,
                          const CorrespondenceParams& params);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBJECT_CORRESPONDENCE_H_
