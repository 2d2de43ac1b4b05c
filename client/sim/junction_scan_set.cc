#include "client/sim/junction_scan_set.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>


namespace placegraph::sim {
namespace {

constexpr int kClasses = kJunctionScanClasses;

// Closes the doors of rooms drawn with `probability`: a room's cells beside a corridor cell
// (its door openings) become wall.
void CloseDoors(GeneratedBuilding& building, double probability, Rng& rng) {
  std::vector<uint8_t> closed(building.rooms.size() + 2, 0);
  for (const Room& room : building.rooms) {
    if (room.label != kCorridorLabel && room.label < closed.size()) closed[room.label] = rng.Bernoulli(probability);
  }
  const GridGeometry& g = building.grid.geometry();
  std::vector<CellIndex> doors;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const uint32_t l = building.labels.LabelAt(CellIndex{x, y});
      if (l == 0 || l == kCorridorLabel || l >= closed.size() || !closed[l]) continue;
      for (const CellIndex n : {CellIndex{x + 1, y}, CellIndex{x - 1, y}, CellIndex{x, y + 1}, CellIndex{x, y - 1}}) {
        if (building.labels.LabelAt(n) == kCorridorLabel) {
          doors.push_back({x, y});
          break;
        }
      }
    }
  }
  for (const CellIndex c : doors) {
    building.grid.set(c, CellState::kOccupied);
    building.labels.set(c, 0);
  }
}

}  // namespace

int MostWantedClass(const std::array<int, kJunctionScanClasses>& quota,
                    const std::array<std::vector<Eigen::Vector2d>, kJunctionScanClasses>& centres) {
  int target = -1;
  for (int c = 0; c < kJunctionScanClasses; ++c) {
    const bool offered = c == 0 || !centres[static_cast<size_t>(c)].empty();
    if (offered && quota[static_cast<size_t>(c)] > 0 &&
        (target < 0 || quota[static_cast<size_t>(c)] > quota[static_cast<size_t>(target)])) {
      target = c;
    }
  }
  return target;
}

Status JunctionScanSetOptions::Validate() const {
  if (buildings < 1) return InvalidArgument("junction scans: buildings must be >= 1");
  if (scans_per_class < 1) return InvalidArgument("junction scans: scans_per_class must be >= 1");
  if (!(door_closed_probability >= 0.0 && door_closed_probability <= 1.0)) {
    return InvalidArgument("junction scans: door_closed_probability must be in [0, 1]");
  }
  if (!(junction_share >= 0.0 && junction_share <= 1.0)) {
    return InvalidArgument("junction scans: junction_share must be in [0, 1]");
  }
  if (!(min_corridor_width_m > 0.0 && min_corridor_width_m <= max_corridor_width_m)) {
    return InvalidArgument("junction scans: 0 < min_corridor_width_m <= max_corridor_width_m must hold");
  }
  if (!(min_door_width_m > 0.0 && min_door_width_m <= max_door_width_m)) {
    return InvalidArgument("junction scans: 0 < min_door_width_m <= max_door_width_m must hold");
  }
  if (scanners.empty()) return InvalidArgument("junction scans: at least one scanner model is needed");
  for (const ScannerModel& m : scanners) {
    if (Status s = m.scan.Validate(); !s.ok()) return InvalidArgument(m.name + ": " + s.message());
    if (Status s = m.dropouts.Validate(); !s.ok()) return InvalidArgument(m.name + ": " + s.message());
  }
  for (const Status& s : {poses.Validate(), clutter.Validate(), truth.Validate(), building.Validate()}) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Result<GeneratedBuilding> JunctionScanBuilding(const JunctionScanSetOptions& options, int index) {
  Rng rng = Rng(options.seed).Fork(2 * static_cast<uint64_t>(index) + 1);
  BuildingOptions building_options = options.building;
  building_options.seed = rng.NextU64();
  building_options.corridor_width_m = rng.Uniform(options.min_corridor_width_m, options.max_corridor_width_m);
  building_options.door_width_m = rng.Uniform(options.min_door_width_m, options.max_door_width_m);
  Result<GeneratedBuilding> building = GenerateBuilding(building_options);
  if (!building.ok()) return building.status();
  CloseDoors(*building, options.door_closed_probability, rng);
  return building;
}

core::Scan TakeJunctionScan(const LaserScanner& laser, const ScannerModel& model, const OccupancyGrid& grid,
                            const ClutterOptions& clutter, const JunctionScanPose& pose, Rng& rng) {
  LaserReadings readings = laser.Scan(pose.position, pose.yaw, rng);
  AddClutter(clutter, grid, model.scan, pose.position, pose.yaw, readings, rng);
  ApplyDropouts(model.dropouts, model.scan.range_max_m, readings, rng);
  core::Scan scan = ToCoreScan(model, std::move(readings));
  scan.pose = core::Pose::Planar(pose.position.x(), pose.position.y(), pose.yaw);
  return scan;
}

Result<std::vector<LabelledScan>> GenerateJunctionScanSet(const JunctionScanSetOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  const Rng root(options.seed);
  std::array<int, kClasses> remaining;
  remaining.fill(options.scans_per_class);
  const int per_building = (options.scans_per_class + options.buildings - 1) / options.buildings;
  std::vector<LabelledScan> out;
  size_t scans_taken = 0;
  // More buildings than asked while a class is short (CROSS junctions are the rarest).
  for (int b = 0; b < 4 * options.buildings; ++b) {
    if (std::all_of(remaining.begin(), remaining.end(), [](int r) { return r <= 0; })) break;
    Result<GeneratedBuilding> building = JunctionScanBuilding(options, b);
    if (!building.ok()) return building.status();
    Rng rng = root.Fork(2 * static_cast<uint64_t>(b) + 2);
    const JunctionTruth truth(building->grid, building->labels, {kCorridorLabel}, options.truth);
    const JunctionPoseSampler sampler(building->grid, building->labels, truth, options.poses);
    std::vector<std::unique_ptr<LaserScanner>> lasers;
    for (const ScannerModel& m : options.scanners) lasers.push_back(std::make_unique<LaserScanner>(building->grid, m.scan));

    std::vector<Eigen::Vector2d> corridor_cells;
    const GridGeometry& g = building->grid.geometry();
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        if (building->labels.LabelAt(CellIndex{x, y}) == kCorridorLabel) corridor_cells.push_back(g.CellToWorld({x, y}));
      }
    }
    std::array<std::vector<Eigen::Vector2d>, kClasses> centres;
    for (const GeneratedJunction& j : building->junctions) centres[static_cast<size_t>(j.type)].push_back(j.position);

    std::array<int, kClasses> quota;
    for (int c = 0; c < kClasses; ++c) quota[static_cast<size_t>(c)] = std::min(per_building, remaining[static_cast<size_t>(c)]);
    const int wanted = [&] {
      int sum = 0;
      for (const int q : quota) sum += std::max(0, q);
      return sum;
    }();
    for (int attempt = 0; attempt < 200 * std::max(1, wanted); ++attempt) {
      // Aim at the class with most scans still wanted that this building has junctions of.
      const int target = MostWantedClass(quota, centres);
      if (target < 0 || corridor_cells.empty()) break;
      Eigen::Vector2d near;
      if (target != 0 && rng.Bernoulli(options.junction_share)) {
        const auto& list = centres[static_cast<size_t>(target)];
        near = list[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(list.size()) - 1))];
      } else {
        near = corridor_cells[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(corridor_cells.size()) - 1))];
      }
      const std::optional<JunctionScanPose> pose = sampler.Sample(near, rng);
      if (!pose) continue;
      const size_t type = static_cast<size_t>(pose->truth);
      if (quota[type] <= 0) continue;
      const size_t m = scans_taken++ % options.scanners.size();
      out.push_back({TakeJunctionScan(*lasers[m], options.scanners[m], building->grid, options.clutter, *pose, rng),
                     pose->truth, options.scanners[m].name, b});
      --quota[type];
      --remaining[type];
    }
  }
  return out;
}

}  // namespace placegraph::sim
