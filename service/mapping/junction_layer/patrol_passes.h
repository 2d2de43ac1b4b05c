// Which clusters each robot is passing, and what each pass saw: the evidence of patrol maintenance
// (lidar-signature-node-classification §1: a junction robots keep passing without observing it is
// gone, a door closed or a corridor blocked). The junction layer keeps one per map.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_PATROL_PASSES_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_PATROL_PASSES_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "service/core/status.h"
#include "service/options/option_table.h"

namespace placegraph::mapping::junction_layer {

struct PatrolOptions {
  // A robot passes a junction while its scans lie this close to it. Only a pass with a straight
  // (gated-in) scan can miss it: a robot that only turned there could not have observed it.
  double pass_radius_m = 1.5;
  // §1: a junction is removed after this many passes in a row that did not observe it.
  int max_missed_passes = 3;

  // Names the broken rule: pass_radius_m > 0, max_missed_passes >= 1.
  Status Validate() const;
  bool operator==(const PatrolOptions&) const = default;
};
const options::OptionTable<PatrolOptions>& PatrolOptionTable();

// A robot's pass by one cluster.
struct Pass {
  bool observed = false;            // a scan of the pass was classified into the cluster
  bool straight = false;            // the pass had a straight scan (a chance to observe it)
  double closest_m = 1e300;         // the robot's closest approach ...
  double odometer_m = 0;            // ... and how far the robot had travelled there
  int64_t stamp_ns = 0;             // ... and the robot's clock there (its scan's stamp)
  double entry_yaw = 0;             // its heading at the pass's first scan (arriving)
  double exit_yaw = 0;              // ... and at its last (leaving)
};

struct EndedPass {
  uint64_t cluster = 0;
  Pass pass;
};

class PatrolPasses {
 public:
  explicit PatrolPasses(const PatrolOptions& options);  // options must be valid

  // One scan of `robot`, stamped `stamp_ns` (`distances`: the clusters within pass_radius_m and how far
  // each is): passes of clusters no longer within reach end and are returned, by cluster id;
  // passes of the clusters within reach start (marked straight when the scan is); `observed`
  // marks the cluster this scan was classified into.
  std::vector<EndedPass> Step(const std::string& robot, double odometer_m, int64_t stamp_ns, double yaw,
                              const std::map<uint64_t, double>& distances, bool straight,
                              std::optional<uint64_t> observed);

  // Cluster `from` merged into `into`: ongoing passes follow it.
  void Merge(uint64_t from, uint64_t into);
  // Cluster `id` is gone: its ongoing passes end unreported.
  void Forget(uint64_t id);

 private:
  PatrolOptions options_;
  std::map<std::string, std::map<uint64_t, Pass>> passes_;  // robot -> cluster -> ongoing pass
};

}  // namespace placegraph::mapping::junction_layer

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_PATROL_PASSES_H_
