#include "client/sim/junction_plan_scans.h"

#include <algorithm>
#include <array>
#include <memory>
#include <optional>

#include "client/sim/room_semantics.h"

namespace placegraph::sim {
namespace {

constexpr int kClasses = kJunctionScanClasses;

}  // namespace

std::vector<uint32_t> PlanCorridorLabels(const World& world, uint64_t seed) {
  const WorldSemantics semantics = MakeWorldSemantics(world, SemanticsOptions{}, seed);
  std::vector<uint32_t> corridors;
  for (size_t i = 0; i < semantics.categories.size(); ++i) {
    if (semantics.categories[i] == RoomCategory::kCorridor) corridors.push_back(static_cast<uint32_t>(i + 1));
  }
  return corridors;
}

Result<std::vector<LabelledScan>> DrawPlanJunctionScans(const World& world, const std::vector<uint32_t>& corridors,
                                                        const JunctionScanSetOptions& options,
                                                        const PlanScanDraw& draw) {
  if (Status s = options.Validate(); !s.ok()) return s;
  std::vector<uint8_t> is_corridor(world.labels.max_label() + 1, 0);
  for (const uint32_t l : corridors) {
    if (l < is_corridor.size()) is_corridor[l] = 1;
  }
  std::vector<Eigen::Vector2d> cells;
  const GridGeometry& g = world.grid.geometry();
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const uint32_t l = world.labels.LabelAt(CellIndex{x, y});
      if (l != 0 && is_corridor[l] && world.grid.IsFree({x, y})) cells.push_back(g.CellToWorld({x, y}));
    }
  }
  if (cells.empty()) return InvalidArgument(world.name + ": no room of the plan reads as a corridor");
  const std::vector<ScannerModel>& scanners = options.scanners;
  const JunctionTruth truth(world.grid, world.labels, corridors, options.truth);
  const JunctionPoseSampler sampler(world.grid, world.labels, truth, options.poses);
  std::vector<std::unique_ptr<LaserScanner>> lasers;
  for (const ScannerModel& m : scanners) lasers.push_back(std::make_unique<LaserScanner>(world.grid, m.scan));
  Rng rng(draw.seed);
  std::vector<LabelledScan> out;
  const auto take = [&](const JunctionScanPose& pose) {
    const size_t m = out.size() % scanners.size();
    out.push_back({TakeJunctionScan(*lasers[m], scanners[m], world.grid, options.clutter, pose, rng), pose.truth,
                   scanners[m].name, draw.building});
  };
  const auto random_cell = [&] {
    return cells[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(cells.size()) - 1))];
  };
  if (!draw.balanced) {
    for (int attempt = 0; static_cast<int>(out.size()) < draw.scans && attempt < 100 * draw.scans; ++attempt) {
      const std::optional<JunctionScanPose> pose = sampler.Sample(random_cell(), rng);
      if (pose) take(*pose);
    }
    return out;
  }
  // Balanced: the corridor lattice's probes say where each class's junctions are.
  std::array<std::vector<Eigen::Vector2d>, kClasses> centres;
  const int step = std::max(1, static_cast<int>(draw.lattice_m / g.resolution));
  for (int y = 0; y < g.height; y += step) {
    for (int x = 0; x < g.width; x += step) {
      const uint32_t l = world.labels.LabelAt(CellIndex{x, y});
      if (l == 0 || !is_corridor[l] || !world.grid.IsFree({x, y})) continue;
      const Eigen::Vector2d p = g.CellToWorld({x, y});
      centres[static_cast<size_t>(truth.At(l, p))].push_back(p);
    }
  }
  std::array<int, kClasses> quota;
  quota[0] = static_cast<int>(draw.none_share * draw.scans + 0.5);
  for (int c = 1; c < kClasses; ++c) quota[static_cast<size_t>(c)] = (draw.scans - quota[0]) / (kClasses - 1);
  for (int attempt = 0; attempt < 100 * draw.scans; ++attempt) {
    const int target = MostWantedClass(quota, centres);
    if (target < 0) break;
    Eigen::Vector2d near;
    const auto& list = centres[static_cast<size_t>(target)];
    if (target != 0 && rng.Bernoulli(draw.junction_share)) {
      near = list[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(list.size()) - 1))];
    } else {
      near = random_cell();
    }
    const std::optional<JunctionScanPose> pose = sampler.Sample(near, rng);
    if (!pose || quota[static_cast<size_t>(pose->truth)] <= 0) continue;
    --quota[static_cast<size_t>(pose->truth)];
    take(*pose);
  }
  return out;
}

}  // namespace placegraph::sim
