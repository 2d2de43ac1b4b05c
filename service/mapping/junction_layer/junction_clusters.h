// Observations of typed scans clustered into junction nodes (lidar-signature-node-classification
// §4: agglomerative, d_max = 4 m, N_min = 2, a node at its cluster's centroid). The junction
// layer owns one per map; patrol maintenance removes clusters through it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_CLUSTERS_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_CLUSTERS_H_

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "service/core/junction_graph.h"
#include "service/core/status.h"
#include "service/options/option_table.h"

namespace placegraph::mapping::junction_layer {

struct JunctionClusteringOptions {
  double d_max_m = 4.0;   // d_max, §4: the largest distance between two observations of one cluster
  int n_min = 2;          // N_min, §4: the observations of its type a cluster needs to be a junction
  int vote_window = 32;   // a junction's type is the vote of its last this many observations

  // Names the broken rule: d_max_m > 0, n_min >= 1, vote_window >= 1.
  Status Validate() const;
  bool operator==(const JunctionClusteringOptions&) const = default;
};
const options::OptionTable<JunctionClusteringOptions>& JunctionClusteringOptionTable();

// One classified scan: where the robot was (the scan pose) and what the classifier said.
struct Observation {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  core::JunctionType type = core::JunctionType::kEnd;  // never NONE
  core::KeyframeRef keyframe;                          // the scan's keyframe (its place is the junction's)
};

// A cluster of observations; a junction once its leading type has N_min of them.
struct Cluster {
  uint64_t id = 0;           // the cluster's own id
  uint64_t junction_id = 0;  // 0 while it is a candidate
  static constexpr size_t kTypes = 5;  // by core::JunctionType
  std::array<uint32_t, kTypes> counts{};                 // every observation, by type
  std::array<Eigen::Vector2d, kTypes> sums{};            // their positions summed, by type
  std::deque<core::JunctionType> recent;                 // the last vote_window types, oldest first
  core::KeyframeRef keyframe;   // of the observation nearest the centroid when it came
  double keyframe_distance_m = 0;

  uint32_t total() const;
  Eigen::Vector2d centroid() const;      // of all its observations
  core::JunctionType type() const;       // the vote of `recent`; ties: more observations, then enum order
  Eigen::Vector2d position() const;      // centroid of its type's observations
  core::Junction AsJunction() const;
};

class JunctionClusters {
 public:
  explicit JunctionClusters(const JunctionClusteringOptions& options);  // options must be valid

  // Adds `o` to the nearest cluster whose centroid lies within d_max / 2 (so every two of its
  // observations lie within about d_max, the paper's bound, without keeping them), or to a new
  // one; a cluster whose centroid then comes within d_max / 2 of another merges into the older.
  // Returns the cluster `o` ended in and appends what changed among junctions to `changes`: a
  // candidate reaching N_min is kJunctionCreated, a junction merged into another kJunctionMerged.
  uint64_t Add(const Observation& o, std::vector<core::JunctionChange>& changes);

  // Removes cluster `id` (patrol maintenance); a junction's removal is appended to `changes`.
  void Remove(uint64_t id, std::vector<core::JunctionChange>& changes);

  // Clusters whose junction position (a candidate: centroid) lies within `radius_m` of `p`, by id.
  std::vector<uint64_t> Near(const Eigen::Vector2d& p, double radius_m) const;

  const std::map<uint64_t, Cluster>& clusters() const { return clusters_; }
  const Cluster* Find(uint64_t id) const;
  // The cluster that is junction `junction_id`, or null.
  const Cluster* FindJunction(uint64_t junction_id) const;
  // Where each merged cluster went, for the caller to follow (cleared by the caller's reads).
  std::vector<std::pair<uint64_t, uint64_t>> TakeMerges();

 private:
  // Merges `from` into `into` (both exist); `into` is the older.
  void Merge(uint64_t from, uint64_t into, std::vector<core::JunctionChange>& changes);
  // Promotes `c` when its leading type has N_min observations, else appends kJunctionUpdated for a junction.
  void Settle(Cluster& c, std::vector<core::JunctionChange>& changes);

  JunctionClusteringOptions options_;
  std::map<uint64_t, Cluster> clusters_;
  std::map<uint64_t, uint64_t> junction_clusters_;  // junction id -> cluster id
  std::vector<std::pair<uint64_t, uint64_t>> merges_;
  uint64_t next_cluster_ = 1;
  uint64_t next_junction_ = 1;
};

}  // namespace placegraph::mapping::junction_layer

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_CLUSTERS_H_
