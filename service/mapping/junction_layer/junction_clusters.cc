#include "service/mapping/junction_layer/junction_clusters.h"

#include <algorithm>
#include <limits>

namespace placegraph::mapping::junction_layer {
namespace {

using Kind = core::JunctionChange::Kind;

size_t Index(core::JunctionType t) { return static_cast<size_t>(t); }

// Two clusters merge when their centroids are within this share of d_max. The classifier reads a
// junction from up to a few metres before it, so each way in leaves its own cluster on its side;
// 3/4 d_max joins those of one junction (measured on generated buildings: at 1/2, junctions split
// into two or three; at 1, neighbouring clusters chained and drifted) and no two junctions of a
// building with 2 m corridors and 4.5 m rooms lie that close.
constexpr double kMergeShare = 0.75;

}  // namespace

Status JunctionClusteringOptions::Validate() const {
  if (!(d_max_m > 0)) return InvalidArgument("d_max_m must be > 0");
  if (n_min < 1) return InvalidArgument("n_min must be >= 1");
  if (vote_window < 1) return InvalidArgument("vote_window must be >= 1");
  if (!(min_support >= 0 && min_support <= 1)) return InvalidArgument("min_support must be in [0, 1]");
  return Status::Ok();
}

const options::OptionTable<JunctionClusteringOptions>& JunctionClusteringOptionTable() {
  using O = JunctionClusteringOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("d_max_m", &O::d_max_m, "d_max, §4: largest distance between two observations of one junction"),
      Field("n_min", &O::n_min, "N_min, §4: observations of its type a cluster needs to be a junction"),
      Field("vote_window", &O::vote_window, "a junction's type is the vote of its last this many observations"),
      Field("min_support", &O::min_support,
            "share of the straight scans near a cluster that must be classified into it for a junction"),
  };
  return table;
}

uint32_t Cluster::total() const {
  uint32_t n = 0;
  for (uint32_t c : counts) n += c;
  return n;
}

Eigen::Vector2d Cluster::centroid() const {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& s : sums) sum += s;
  const uint32_t n = total();
  return n == 0 ? sum : Eigen::Vector2d(sum / n);
}

core::JunctionType Cluster::type() const {
  std::array<uint32_t, kTypes> votes{};
  for (core::JunctionType t : recent) ++votes[Index(t)];
  size_t best = Index(core::JunctionType::kEnd);
  for (size_t t = Index(core::JunctionType::kEnd); t < kTypes; ++t) {
    if (votes[t] > votes[best] || (votes[t] == votes[best] && counts[t] > counts[best])) best = t;
  }
  return static_cast<core::JunctionType>(best);
}

Eigen::Vector2d Cluster::position() const {
  const size_t t = Index(type());
  return counts[t] == 0 ? centroid() : Eigen::Vector2d(sums[t] / counts[t]);
}

core::Junction Cluster::AsJunction() const {
  return {junction_id, type(), position(), total(), keyframe};
}

JunctionClusters::JunctionClusters(const JunctionClusteringOptions& options) : options_(options) {}

uint64_t JunctionClusters::Add(const Observation& o, std::vector<core::JunctionChange>& changes) {
  const double join = options_.d_max_m / 2;
  uint64_t nearest = 0;
  double nearest_d = std::numeric_limits<double>::infinity();
  for (const auto& [id, c] : clusters_) {
    const double d = (c.centroid() - o.position).norm();
    if (d <= join && d < nearest_d) {
      nearest = id;
      nearest_d = d;
    }
  }
  if (nearest == 0) {
    nearest = next_cluster_++;
    clusters_[nearest].id = nearest;
  }
  Cluster& c = clusters_[nearest];
  c.counts[Index(o.type)] += 1;
  c.sums[Index(o.type)] += o.position;
  c.recent.push_back(o.type);
  while (c.recent.size() > static_cast<size_t>(options_.vote_window)) c.recent.pop_front();
  const double d = (c.centroid() - o.position).norm();
  if (c.keyframe.robot_id.empty() || d < c.keyframe_distance_m) {
    c.keyframe = o.keyframe;
    c.keyframe_distance_m = d;
  }
  Settle(c, changes);

  // Its centroid moved: it may now reach another cluster (two approaches to one junction).
  uint64_t at = nearest;
  for (bool merged = true; merged;) {
    merged = false;
    const Eigen::Vector2d centre = clusters_.at(at).centroid();
    for (const auto& [id, other] : clusters_) {
      if (id == at || (other.centroid() - centre).norm() > kMergeShare * options_.d_max_m) continue;
      const uint64_t into = std::min(id, at), from = std::max(id, at);
      Merge(from, into, changes);
      at = into;
      merged = true;
      break;
    }
  }
  return at;
}

void JunctionClusters::Settle(Cluster& c, std::vector<core::JunctionChange>& changes) {
  if (c.junction_id != 0) {
    changes.push_back({Kind::kJunctionUpdated, c.junction_id, 0});
    return;
  }
  if (c.counts[Index(c.type())] < static_cast<uint32_t>(options_.n_min)) return;
  if (c.total() < options_.min_support * c.exposures) return;
  if (admit_ && !admit_(c.keyframe)) return;
  c.junction_id = next_junction_++;
  junction_clusters_[c.junction_id] = c.id;
  changes.push_back({Kind::kJunctionCreated, c.junction_id, 0});
}

void JunctionClusters::Reconsider(std::vector<core::JunctionChange>& changes) {
  for (auto& [id, c] : clusters_) {
    if (c.junction_id == 0) Settle(c, changes);
  }
}

void JunctionClusters::Merge(uint64_t from, uint64_t into, std::vector<core::JunctionChange>& changes) {
  Cluster& a = clusters_.at(into);
  Cluster& b = clusters_.at(from);
  for (size_t t = 0; t < Cluster::kTypes; ++t) {
    a.counts[t] += b.counts[t];
    a.sums[t] += b.sums[t];
  }
  a.exposures += b.exposures;
  a.recent.insert(a.recent.end(), b.recent.begin(), b.recent.end());
  while (a.recent.size() > static_cast<size_t>(options_.vote_window)) a.recent.pop_front();
  const double db = (b.centroid() - a.centroid()).norm();
  if (a.keyframe.robot_id.empty() || (!b.keyframe.robot_id.empty() && db < a.keyframe_distance_m)) {
    a.keyframe = b.keyframe;
    a.keyframe_distance_m = db;
  }
  if (b.junction_id != 0) {
    if (a.junction_id == 0) {
      a.junction_id = b.junction_id;  // the junction clients know goes on under its id
      junction_clusters_[a.junction_id] = into;
    } else {
      changes.push_back({Kind::kJunctionMerged, b.junction_id, a.junction_id});
      junction_clusters_.erase(b.junction_id);
    }
  }
  merges_.emplace_back(from, into);
  clusters_.erase(from);
  Settle(clusters_.at(into), changes);
}

void JunctionClusters::Remove(uint64_t id, std::vector<core::JunctionChange>& changes) {
  auto it = clusters_.find(id);
  if (it == clusters_.end()) return;
  if (it->second.junction_id != 0) {
    changes.push_back({Kind::kJunctionRemoved, it->second.junction_id, 0});
    junction_clusters_.erase(it->second.junction_id);
  }
  clusters_.erase(it);
}

void JunctionClusters::Expose(const Eigen::Vector2d& p) {
  for (auto& [id, c] : clusters_) {
    if ((c.centroid() - p).norm() <= options_.d_max_m / 2) ++c.exposures;
  }
}

std::vector<uint64_t> JunctionClusters::Near(const Eigen::Vector2d& p, double radius_m) const {
  std::vector<uint64_t> near;
  for (const auto& [id, c] : clusters_) {
    const Eigen::Vector2d at = c.junction_id ? c.position() : c.centroid();
    if ((at - p).norm() <= radius_m) near.push_back(id);
  }
  return near;
}

const Cluster* JunctionClusters::Find(uint64_t id) const {
  auto it = clusters_.find(id);
  return it == clusters_.end() ? nullptr : &it->second;
}

const Cluster* JunctionClusters::FindJunction(uint64_t junction_id) const {
  auto it = junction_clusters_.find(junction_id);
  return it == junction_clusters_.end() ? nullptr : Find(it->second);
}

std::vector<std::pair<uint64_t, uint64_t>> JunctionClusters::TakeMerges() {
  std::vector<std::pair<uint64_t, uint64_t>> merges;
  merges.swap(merges_);
  return merges;
}

}  // namespace placegraph::mapping::junction_layer
