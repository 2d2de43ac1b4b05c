// The junctions a plan really has, as points with a type, for scoring a junction map: read from
// the simulator's own ground truth (sim::JunctionTruth) over the plan's corridors. placegraph-eval
// junctions and the junction-map tests compare the daemon's junctions against them.
#ifndef PLACEGRAPH_CLIENT_EVAL_TRUE_JUNCTIONS_H_
#define PLACEGRAPH_CLIENT_EVAL_TRUE_JUNCTIONS_H_

#include <cstddef>
#include <vector>

#include "client/eval/junction_map_scorer.h"
#include "client/sim/junction_truth.h"
#include "client/sim/room_semantics.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::eval {

struct TrueJunctionOptions {
  double sample_spacing_m = 0.25;  // the corridors are probed on a lattice this fine
  size_t min_samples = 3;          // a junction region needs this many probes (fewer: a speck)
  sim::JunctionTruthOptions truth;  // the simulator's type rule, as SimulateRun labels keyframes

  // Names the broken rule: spacing > 0, min_samples >= 1, truth valid.
  Status Validate() const;
};

// How: every lattice point on a free cell of a corridor room is typed by sim::JunctionTruth::At
// (the rule that labels the simulator's keyframes: corridor outlets around the corridor's middle).
// Points typed END, T, L or CROSS that touch (8-neighbours on the lattice) form one junction
// region whatever their types; its type is the most common type among its points (ties: the
// higher outlet count), and it sits at the mean of those points' probe origins (the corridor's
// middle near each point, JunctionTruth::ProbeOrigin), so an END sits on the corridor's centre
// line. Regions of fewer than min_samples points are dropped. Corridor rooms are those
// sim::MakeWorldSemantics calls corridors for `semantics_seed`, as in SimulateRun.
// For generated buildings the generator's own junctions (World::junctions) say the same; a test
// holds the two together. INVALID_ARGUMENT when the options do not validate.
Result<std::vector<JunctionPoint>> TrueJunctions(const sim::World& world, const sim::SemanticsOptions& semantics,
                                                 uint64_t semantics_seed, const TrueJunctionOptions& options);

// The rooms sim::MakeWorldSemantics calls corridors for `semantics_seed` (as SimulateRun does).
std::vector<uint32_t> CorridorLabels(const sim::World& world, const sim::SemanticsOptions& semantics,
                                     uint64_t semantics_seed);

// The junctions of `truth` with some position of `visited` within `radius_m`: what robots that
// drove through `visited` could have seen (a junction no robot came near is not a miss).
std::vector<JunctionPoint> VisitedJunctions(const std::vector<JunctionPoint>& truth,
                                            const std::vector<Eigen::Vector2d>& visited, double radius_m);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_TRUE_JUNCTIONS_H_
