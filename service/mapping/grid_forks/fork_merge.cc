#include "service/mapping/grid_forks/fork_merge.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>

namespace placegraph::mapping::grid_forks {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Connected components of the candidates under "within radius" (union-find over a cell hash would
// be faster; plans have a few thousand candidates at most, so pairs are fine).
std::vector<std::vector<size_t>> Chains(const std::vector<ForkCandidate>& candidates, double radius) {
  std::vector<size_t> parent(candidates.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t i = 0; i < candidates.size(); ++i) {
    for (size_t j = i + 1; j < candidates.size(); ++j) {
      if ((candidates[i].position - candidates[j].position).norm() <= radius) parent[find(i)] = find(j);
    }
  }
  std::vector<std::vector<size_t>> groups(candidates.size());
  for (size_t i = 0; i < candidates.size(); ++i) groups[find(i)].push_back(i);
  std::erase_if(groups, [](const auto& g) { return g.empty(); });
  return groups;
}

core::JunctionType ModalType(const std::vector<ForkCandidate>& candidates, const std::vector<size_t>& chain) {
  std::array<int, 5> votes{};
  for (const size_t i : chain) ++votes[static_cast<size_t>(candidates[i].scan.type)];
  // Ties go to more roads: END, L, T, CROSS in rising road count.
  core::JunctionType best = core::JunctionType::kEnd;
  for (const core::JunctionType t : {core::JunctionType::kL, core::JunctionType::kT, core::JunctionType::kCross}) {
    if (votes[static_cast<size_t>(t)] >= votes[static_cast<size_t>(best)]) best = t;
  }
  return best;
}

// The roads of the modal candidate nearest the centroid, each replaced by the narrowest road any
// modal candidate sees within θ_th2 of its direction.
std::vector<Road> ForkRoads(const std::vector<const ForkCandidate*>& modal, const Eigen::Vector2d& centroid,
                            double theta_th2_rad) {
  const ForkCandidate* reference = *std::min_element(modal.begin(), modal.end(), [&](const auto* a, const auto* b) {
    return (a->position - centroid).squaredNorm() < (b->position - centroid).squaredNorm();
  });
  std::vector<Road> roads = reference->scan.roads;
  for (Road& road : roads) {
    const double direction = road.direction_rad;
    for (const ForkCandidate* c : modal) {
      for (const Road& r : c->scan.roads) {
        if (IncludedAngle(direction, r.direction_rad) < theta_th2_rad && r.width_m < road.width_m) road = r;
      }
    }
  }
  return roads;
}

}  // namespace

RoadLine RoadLineOf(const Road& road) {
  RoadLine line;
  line.point = 0.5 * (road.side_a + road.side_b);
  const Eigen::Vector2d across = road.side_b - road.side_a;
  if (across.norm() > 0.0) {
    line.direction = Eigen::Vector2d(-across.y(), across.x()).normalized();
  } else {
    line.direction = Eigen::Vector2d(std::cos(road.direction_rad), std::sin(road.direction_rad));
  }
  return line;
}

std::optional<Eigen::Vector2d> LineIntersection(const RoadLine& a, const RoadLine& b, double min_angle_rad) {
  const double cross = a.direction.x() * b.direction.y() - a.direction.y() * b.direction.x();
  if (std::abs(cross) < std::sin(min_angle_rad)) return std::nullopt;
  const Eigen::Vector2d d = b.point - a.point;
  const double t = (d.x() * b.direction.y() - d.y() * b.direction.x()) / cross;
  return a.point + t * a.direction;
}

std::vector<GridFork> MergeForkCandidates(const std::vector<ForkCandidate>& candidates,
                                          const GridForkOptions& options) {
  std::vector<GridFork> forks;
  for (const std::vector<size_t>& chain : Chains(candidates, options.merge_radius_m)) {
    if (static_cast<int>(chain.size()) < options.min_candidates) continue;
    GridFork fork;
    fork.type = ModalType(candidates, chain);
    fork.candidates = static_cast<int>(chain.size());
    std::vector<const ForkCandidate*> modal;
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (const size_t i : chain) {
      if (candidates[i].scan.type != fork.type) continue;
      modal.push_back(&candidates[i]);
      centroid += candidates[i].position;
    }
    centroid /= static_cast<double>(modal.size());
    fork.roads = ForkRoads(modal, centroid, options.theta_th2_deg * kDegree);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int crossings = 0;
    for (size_t a = 0; a < fork.roads.size(); ++a) {
      for (size_t b = a + 1; b < fork.roads.size(); ++b) {
        const auto x = LineIntersection(RoadLineOf(fork.roads[a]), RoadLineOf(fork.roads[b]),
                                        options.theta_th1_deg * kDegree);
        if (!x) continue;
        sum += *x;
        ++crossings;
      }
    }
    fork.position = centroid;
    if (crossings > 0 && (sum / crossings - centroid).norm() <= options.max_shift_m) fork.position = sum / crossings;
    forks.push_back(std::move(fork));
  }
  return forks;
}

}  // namespace placegraph::mapping::grid_forks
