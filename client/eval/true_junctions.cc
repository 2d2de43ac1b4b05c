#include "client/eval/true_junctions.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>


namespace placegraph::eval {

Status TrueJunctionOptions::Validate() const {
  if (!(sample_spacing_m > 0.0)) return InvalidArgument("sample_spacing_m must be > 0");
  if (min_samples < 1) return InvalidArgument("min_samples must be >= 1");
  return truth.Validate();
}

std::vector<uint32_t> CorridorLabels(const sim::World& world, const sim::SemanticsOptions& semantics,
                                     uint64_t semantics_seed) {
  const sim::WorldSemantics categories = sim::MakeWorldSemantics(world, semantics, semantics_seed);
  std::vector<uint32_t> corridors;
  for (size_t i = 0; i < categories.categories.size(); ++i) {
    if (categories.categories[i] == sim::RoomCategory::kCorridor) corridors.push_back(static_cast<uint32_t>(i + 1));
  }
  return corridors;
}

Result<std::vector<JunctionPoint>> TrueJunctions(const sim::World& world, const sim::SemanticsOptions& semantics,
                                                 uint64_t semantics_seed, const TrueJunctionOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  const sim::JunctionTruth truth(world.grid, world.labels, CorridorLabels(world, semantics, semantics_seed),
                                 options.truth);

  // The lattice over the grid, each point typed (NONE off corridors).
  const sim::GridGeometry& g = world.grid.geometry();
  const int nx = std::max(1, static_cast<int>(g.width * g.resolution / options.sample_spacing_m));
  const int ny = std::max(1, static_cast<int>(g.height * g.resolution / options.sample_spacing_m));
  auto position = [&](int i, int j) {
    return Eigen::Vector2d(g.origin + options.sample_spacing_m * Eigen::Vector2d(i + 0.5, j + 0.5));
  };
  std::vector<core::JunctionType> type(static_cast<size_t>(nx) * static_cast<size_t>(ny), core::JunctionType::kNone);
  auto index = [&](int i, int j) { return static_cast<size_t>(j) * static_cast<size_t>(nx) + static_cast<size_t>(i); };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector2d p = position(i, j);
      const sim::CellIndex c = world.grid.WorldToCell(p);
      if (!world.grid.IsFree(c)) continue;
      type[index(i, j)] = truth.At(world.labels.LabelAt(c), p);
    }
  }

  // Regions of touching junction points, whatever their types.
  std::vector<JunctionPoint> out;
  std::vector<bool> seen(type.size(), false);
  for (int j0 = 0; j0 < ny; ++j0) {
    for (int i0 = 0; i0 < nx; ++i0) {
      if (seen[index(i0, j0)] || type[index(i0, j0)] == core::JunctionType::kNone) continue;
      std::vector<std::pair<int, int>> region;
      std::deque<std::pair<int, int>> todo{{i0, j0}};
      seen[index(i0, j0)] = true;
      while (!todo.empty()) {
        const auto [i, j] = todo.front();
        todo.pop_front();
        region.emplace_back(i, j);
        for (int dj = -1; dj <= 1; ++dj) {
          for (int di = -1; di <= 1; ++di) {
            const int a = i + di, b = j + dj;
            if (a < 0 || b < 0 || a >= nx || b >= ny || seen[index(a, b)]) continue;
            if (type[index(a, b)] == core::JunctionType::kNone) continue;
            seen[index(a, b)] = true;
            todo.emplace_back(a, b);
          }
        }
      }
      if (region.size() < options.min_samples) continue;
      std::array<size_t, kJunctionTypes> votes{};
      for (const auto& [i, j] : region) ++votes[static_cast<size_t>(type[index(i, j)])];
      // Ties go to the type with more outlets: END < L < T < CROSS.
      constexpr std::array<core::JunctionType, 4> kByOutlets = {core::JunctionType::kEnd, core::JunctionType::kL,
                                                                core::JunctionType::kT, core::JunctionType::kCross};
      core::JunctionType winner = kByOutlets[0];
      for (const core::JunctionType t : kByOutlets) {
        if (votes[static_cast<size_t>(t)] >= votes[static_cast<size_t>(winner)]) winner = t;
      }
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (const auto& [i, j] : region) {
        if (type[index(i, j)] == winner) sum += truth.ProbeOrigin(position(i, j));
      }
      out.push_back({winner, sum / static_cast<double>(votes[static_cast<size_t>(winner)])});
    }
  }
  return out;
}

std::vector<JunctionPoint> VisitedJunctions(const std::vector<JunctionPoint>& truth,
                                            const std::vector<Eigen::Vector2d>& visited, double radius_m) {
  std::vector<JunctionPoint> out;
  for (const JunctionPoint& j : truth) {
    const bool near = std::any_of(visited.begin(), visited.end(), [&](const Eigen::Vector2d& p) {
      return (p - j.position).squaredNorm() <= radius_m * radius_m;
    });
    if (near) out.push_back(j);
  }
  return out;
}

}  // namespace placegraph::eval
