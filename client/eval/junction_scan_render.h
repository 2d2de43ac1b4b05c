// A picture of one simulated junction scan on its plan: the plan around the pose (corridor
// cells tinted), the scan's returns, the robot's heading and, below, its signature with the
// true and predicted types. `placegraph-eval junctions --failures-png DIR` draws misclassified
// scans with it, to see whether the classifier or the truth is wrong.
#ifndef PLACEGRAPH_CLIENT_EVAL_JUNCTION_SCAN_RENDER_H_
#define PLACEGRAPH_CLIENT_EVAL_JUNCTION_SCAN_RENDER_H_

#include <cstdint>
#include <filesystem>
#include <vector>

#include "client/sim/junction_scan_set.h"
#include "client/sim/world.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::eval {

struct JunctionScanRenderOptions {
  double half_extent_m = 10.0;  // the picture spans this far either side of the pose
  int pixels_per_cell = 2;      // image pixels per plan cell
};

// Writes `png`. `corridors` lists the plan's corridor labels (tinted), `predicted` is what the
// classifier said. InvalidArgument when the PNG cannot be written.
Status RenderJunctionScan(const sim::World& world, const std::vector<uint32_t>& corridors,
                          const sim::LabelledScan& scan, core::JunctionType predicted,
                          const std::filesystem::path& png, const JunctionScanRenderOptions& options = {});

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_JUNCTION_SCAN_RENDER_H_
