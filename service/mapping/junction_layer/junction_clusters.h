// Observations of typed scans clustered into junction nodes (lidar-signature-node-classification
// §4: agglomerative, d_max = 4 m, N_min = 2, a node at its cluster's centroid). The junction
// layer owns one per map; patrol maintenance removes clusters through it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_CLUSTERS_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_CLUSTERS_H_

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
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
  // A cluster is a junction only while at least this share of the straight scans within d_max / 2
  // of it were classified into it: an open door read as a side outlet now and then is no junction.
  double min_support = 0.6;

  // Names the broken rule: d_max_m > 0, n_min >= 1, vote_window >= 1, min_support in [0, 1].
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
  uint32_t exposures = 0;       // straight scans within d_max / 2 of it (its observations among them)

  uint32_t total() const;
  Eigen::Vector2d centroid() const;      // of all its observations
  core::JunctionType type() const;       // the vote of `recent`; ties: more observations, then enum order
  Eigen::Vector2d position() const;      // centroid of its type's observations
  core::Junction AsJunction() const;
};

class JunctionClusters {
 public:
  // Whether a candidate whose observation nearest it was taken at `keyframe` may become a
  // junction (the mapping worker: the keyframe lies in a corridor place); null admits every one.
  using Admission = std::function<bool(const core::KeyframeRef& keyframe)>;

  explicit JunctionClusters(const JunctionClusteringOptions& options);  // options must be valid
  void SetAdmission(Admission admit) { admit_ = std::move(admit); }

  // A straight scan at `p`: every cluster within d_max / 2 of it was exposed to the classifier.
  void Expose(const Eigen::Vector2d& p);

  // Adds `o` to the nearest cluster whose centroid lies within d_max / 2 (so every two of its
  // observations lie within about d_max, the paper's bound, without keeping them), or to a new
  // one; a cluster whose centroid then comes within 3/4 d_max of another merges into the older
  // (each way into a junction leaves observations on its side: junction_clusters.cc says why).
  // A candidate becomes a junction once its type has N_min observations, they are min_support of
  // its exposures, and the admission (if any) admits its keyframe.
  // Returns the cluster `o` ended in and appends what changed among junctions to `changes`: a
  // candidate reaching N_min is kJunctionCreated, a junction merged into another kJunctionMerged.
  uint64_t Add(const Observation& o, std::vector<core::JunctionChange>& changes);

  // Promotes the candidates that now qualify: the admission may admit what it refused before (a
  // keyframe's place decided, a corridor place grown long enough to be guessed one).
  void Reconsider(std::vector<core::JunctionChange>& changes);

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
  Admission admit_;
  std::map<uint64_t, Cluster> clusters_;
  std::map<uint64_t, uint64_t> junction_clusters_;  // junction id -> cluster id
  std::vector<std::pair<uint64_t, uint64_t>> merges_;
  uint64_t next_cluster_ = 1;
  uint64_t next_junction_ = 1;
};

}  // namespace placegraph::mapping::junction_layer

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_CLUSTERS_H_
