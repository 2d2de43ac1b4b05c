// The fork detector's constants (semantic-fork-topology §"The type of intersection-oriented
// topological nodes"): how candidate points scan for roads, which roads count, how forks merge.
// DetectForks reads them; placegraph import-grid and placegraph-eval import-grid fill them.
#ifndef PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_GRID_FORK_OPTIONS_H_
#define PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_GRID_FORK_OPTIONS_H_

#include "service/core/status.h"

namespace placegraph::mapping::grid_forks {

struct GridForkOptions {
  double candidate_spacing_m = 0.2;  // one skeleton candidate per square of this side
  double skeleton_angle_deg = 120.0;  // skeleton cells whose nearest walls are closer in angle are pruned (room corners)
  int num_rays = 72;                 // scan directions all round a candidate
  double scan_radius_m = 2.0;        // R: a ray is unobstructed when it reaches max(R, k_R x the width here)
  double scan_width_factor = 1.1;    // k_R: wide corridors are scanned farther, so they read like narrow ones
  double road_depth_factor = 1.75;   // k_D: a sector is a road when one of its rays reaches k_D x R
  double min_sector_deg = 15.0;      // narrower unobstructed sectors are no road
  // w_min: roads narrower than this are dropped. The paper's 0.5 m lets every office door make a
  // fork; 1.1 m (chosen on the tuning plans) keeps doors out and corridors in.
  double min_road_width_m = 1.1;
  double min_road_length_m = 1.0;    // l_min: roads shorter than this beyond their mouth are dropped (paper: 1 m)
  double theta_th1_deg = 20.0;       // θ_th1: two roads this close to opposite are one straight road (no fork)
  double theta_th2_deg = 30.0;       // θ_th2: two roads whose directions are closer than this are one road
  int side_points = 6;               // closed rays each side of a road whose hit points form O(i-1), O(i+1)
  // Forks are kept in corridors only (CorridorRegions): the free space left when passages narrower
  // than w_min are closed, in pieces whose skeleton is at most this wide ...
  double corridor_max_width_m = 5.0;
  // ... and at least this many widths long (not in the paper: its robot met no rooms; both
  // chosen on the tuning plans, over widths 4, 5, 6, 10 and aspects 0 to 14). 0 keeps every piece.
  double corridor_min_aspect = 7.0;
  double merge_radius_m = 0.45;      // fork candidates this close (chained) are one fork
  int min_candidates = 3;            // a fork needs this many candidates (fewer: a speck)
  double max_shift_m = 1.5;          // the lines' mean intersection farther than this from the candidates is ignored

  // Names the broken rule: positive spacing, skeleton angle in [0, 180], radius, widths and length; k_D >= 1; rays >= 8;
  // angles in (0, 180); side points and candidates >= 1; positive merge radius and shift.
  Status Validate() const;
};

}  // namespace placegraph::mapping::grid_forks

#endif  // PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_GRID_FORK_OPTIONS_H_
