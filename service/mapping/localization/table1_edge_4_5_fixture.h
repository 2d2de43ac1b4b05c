// Table 1 of topological-localization-edge-weights: the annotated objects of the edge 4 -> 5
// (visibility, class, d_n, d_e from reference node 4) and what the robot detected travelling it.
// Table 2's worked example (W = 0.72) is built from it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_TABLE1_EDGE_4_5_FIXTURE_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_TABLE1_EDGE_4_5_FIXTURE_H_

#include <cstdint>
#include <vector>

#include "service/core/queries.h"

namespace placegraph::mapping::localization::table1 {

inline constexpr uint16_t kDoor = 1, kWindow = 2, kPlant = 3;

struct AnnotatedRow {
  int8_t visibility;
  uint16_t class_id;
  double d_n_m, d_e_m;
};

inline const std::vector<AnnotatedRow>& Annotated() {
  static const std::vector<AnnotatedRow> rows = {
      {0, kDoor, 3, 1.87},      {0, kDoor, 3, -1.87},     {1, kWindow, 4.77, 1.22}, {1, kWindow, 5.22, -0.19},
      {1, kWindow, 4.77, -0.67}, {1, kPlant, 4.4, -0.19}, {-1, kDoor, -0.55, -0.22},
  };
  return rows;
}

// Detected class and d_n (m) travelling 4 -> 5 (the table's last two columns).
inline const std::vector<core::ObservedObject>& Detected() {
  static const std::vector<core::ObservedObject> objects = {
      {kDoor, 0.f, 15.70f, 0},  {kWindow, 0.f, 2.26f, 0}, {kWindow, 0.f, 4.66f, 0}, {kWindow, 0.f, 4.51f, 0},
      {kPlant, 0.f, 2.71f, 0},  {kPlant, 0.f, 2.40f, 0},  {kPlant, 0.f, 15.70f, 0},
  };
  return objects;
}

}  // namespace placegraph::mapping::localization::table1

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_TABLE1_EDGE_4_5_FIXTURE_H_
