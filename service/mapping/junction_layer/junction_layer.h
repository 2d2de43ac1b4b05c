// The online junction layer of one map (lidar-signature-node-classification §1, §3-4): every
// robot's scans, classified while the robot moves straight, clustered into typed junctions,
// linked by corridor edges in the order robots pass them, and kept up to date while robots
// patrol. The mapping worker feeds it; several robots feed one layer.
//
// Order: each robot's scans are taken in increasing scan id; a scan at or below the robot's last
// taken id is a repeat and changes nothing. Across robots the layer takes scans in the order it is
// given them (the mapping worker's, which a restart replays from the mapping log). How robots
// interleave can change which candidate an observation joins only while two candidates of one
// junction are less than d_max apart, and the numbering of junction ids; junctions more than
// d_max from each other, their types and their edges do not depend on it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_LAYER_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_LAYER_H_

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "service/core/ingest_messages.h"
#include "service/core/junction_graph.h"
#include "service/mapping/junction_layer/corridor_edges.h"
#include "service/mapping/junction_layer/junction_clusters.h"
#include "service/mapping/junction_layer/junction_layer_options.h"
#include "service/mapping/junction_layer/patrol_passes.h"
#include "service/mapping/junction_layer/straight_motion_gate.h"
#include "service/mapping/junctions/junction_classifier_interface.h"

namespace placegraph::mapping::junction_layer {

// Where a robot was at one scan, and which keyframe the scan belongs to.
struct ScanPose {
  std::string robot_id;
  uint64_t scan_id = 0;
  int64_t stamp_ns = 0;  // the robot's clock: traversal times are differences of it
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double yaw = 0;
  core::KeyframeRef keyframe;  // {robot, 0} when the scan has none
  std::optional<Eigen::Vector2d> observed_at;  // where an observation goes (PlaceObservation); else position
};

// A robot went along a corridor edge: the edge objects it saw meanwhile belong to it.
struct Traversal {
  std::string robot_id;
  uint64_t edge_id = 0;        // the layer's id
  uint64_t from_junction = 0;  // where it started along the edge
  // The robot's clock from its closest approach to one junction to its closest approach to the
  // other (the scans its length is measured between); none when the clock ran backwards.
  std::optional<double> seconds;
};

class JunctionLayer {
 public:
  // Classifies nothing itself: the classify callback of Step, or `classifier` in AddScan (which
  // must outlive the layer; may be null when only Step is used). Options must be valid.
  JunctionLayer(const JunctionLayerOptions& options, const junctions::JunctionClassifierInterface* classifier);

  // Takes one scan: classified with the classifier when the robot moves straight. Returns what
  // changed in the layer's ids (junction ids, corridor edge ids). Not thread-safe.
  std::vector<core::JunctionChange> AddScan(const core::Scan& scan);
  // The same for a scan already reduced to its pose: `classify` is called (only) when the gate is
  // open and returns the scan's type, or nullopt when the scan cannot be classified.
  std::vector<core::JunctionChange> Step(const ScanPose& pose,
                                         const std::function<std::optional<core::JunctionType>()>& classify);

  // Where a candidate may become a junction (JunctionClusters::Admission); null: anywhere.
  void SetAdmission(JunctionClusters::Admission admit) { clusters_.SetAdmission(std::move(admit)); }

  // The live junctions by id, and the corridor edges by id.
  std::map<uint64_t, core::Junction> junctions() const;
  const std::map<uint64_t, core::CorridorEdge>& edges() const { return edges_.edges(); }
  // The timed traversals of corridor edge `id` (the layer's id); null when none.
  const core::TraversalTimes* TimesOf(uint64_t id) const { return edges_.TimesOf(id); }
  // Where junction `id` is now; none when it is not a live junction.
  std::optional<Eigen::Vector2d> JunctionPosition(uint64_t id) const;
  // The traversals since the last call, in the order they ended.
  std::vector<Traversal> TakeTraversals() { return std::exchange(traversals_, {}); }
  // Every cluster, candidates too (placegraph-eval says why a junction is missing from them).
  const JunctionClusters& clusters() const { return clusters_; }
  // Scans classified so far (the gate let them through and the classifier answered).
  uint64_t classified_scans() const { return classified_; }

 private:
  struct RobotState {
    explicit RobotState(const StraightMotionGateOptions& gate) : gate(gate) {}
    StraightMotionGate gate;
    uint64_t last_scan_id = 0;
    bool has_scan = false;
    Eigen::Vector2d last_position = Eigen::Vector2d::Zero();
    double odometer_m = 0;
    // The junction the robot last passed, where it came closest to it.
    uint64_t last_junction = 0;
    double last_odometer_m = 0;  // at its closest approach
    int64_t last_stamp_ns = 0;   // ... and the stamp of that scan
    double last_exit_yaw = 0;    // heading leaving it
  };

  // Applies what the clusters did (merges, removals) to the passes, misses, edges and robots.
  void Follow(std::vector<core::JunctionChange>& changes);
  // A pass of `robot` ended: misses, removal, and the corridor edge from its last junction.
  void EndPass(const std::string& robot_id, RobotState& robot, const EndedPass& ended,
               std::vector<core::JunctionChange>& changes);

  const JunctionLayerOptions options_;
  const junctions::JunctionClassifierInterface* const classifier_;
  JunctionClusters clusters_;
  PatrolPasses passes_;
  CorridorEdges edges_;
  std::map<uint64_t, int> misses_;  // cluster id -> passes in a row that did not observe it
  std::map<std::string, RobotState> robots_;
  uint64_t classified_ = 0;
  std::vector<Traversal> traversals_;
};

}  // namespace placegraph::mapping::junction_layer

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_LAYER_H_
