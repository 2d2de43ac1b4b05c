// placegraph-sim's command-line flags for the world, the fleet and every sensor and SLAM
// error model, and the SimulationOptions they give. sim_main.cc and its tests call these.
#ifndef PLACEGRAPH_CLIENT_SIM_SIM_FLAGS_H_
#define PLACEGRAPH_CLIENT_SIM_SIM_FLAGS_H_

#include "service/options/flags.h"
#include "client/sim/simulation_options.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::sim {

// Declares --world, --robots, --seed, --map and the model flags; defaults are the options' own.
void DefineSimulationFlags(options::Flags& flags);

// The options the parsed flags describe. INVALID_ARGUMENT naming the flag whose value is no
// number, or the broken rule when the options do not validate.
Result<SimulationOptions> SimulationOptionsFromFlags(const options::Flags& flags);

// The world --world names: a ROS map YAML, a floor-plan PNG (with its _gt_segmentation.png
// when present), or, without --world, a building generated from --seed.
Result<World> WorldFromFlags(const options::Flags& flags);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_SIM_FLAGS_H_
