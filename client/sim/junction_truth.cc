#include "client/sim/junction_truth.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "client/sim/robot_simulator.h"
#include "client/sim/wall_distance.h"

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kOpenSpaceDeg = 270.0;

constexpr int kChordDirections = 8;  // chords probed through a cell for the passage width

constexpr double kOffsetPenalty = 0.5;  // metres of wall distance a metre of offset costs

}  // namespace

Status JunctionTruthOptions::Validate() const {
  if (!(probe_radius_m > 0.0)) return InvalidArgument("probe_radius_m must be > 0");
  if (!(probe_width_factor > 0.0)) return InvalidArgument("probe_width_factor must be > 0");
  if (!(outlet_depth_factor >= 1.0)) return InvalidArgument("outlet_depth_factor must be >= 1");
  if (!(centre_search_m >= 0.0)) return InvalidArgument("centre_search_m must be >= 0");
  if (num_rays < 8) return InvalidArgument("num_rays must be >= 8");
  if (!(min_outlet_deg > 0.0 && min_outlet_deg < 180.0)) return InvalidArgument("min_outlet_deg must be in (0, 180)");
  if (!(straight_tolerance_deg > 0.0 && straight_tolerance_deg < 180.0)) {
    return InvalidArgument("straight_tolerance_deg must be in (0, 180)");
  }
  if (!(min_passage_width_m >= 0.0)) return InvalidArgument("min_passage_width_m must be >= 0");
  if (!(corridor_door_m >= 0.0)) return InvalidArgument("corridor_door_m must be >= 0");
  return Status::Ok();
}

JunctionTruth::JunctionTruth(const OccupancyGrid& grid, const RoomLabelImage& labels,
                             const std::vector<uint32_t>& corridor_labels, const JunctionTruthOptions& options)
    : grid_(grid), labels_(labels), options_(options), wall_distance_(WallDistance(grid)) {
  assert(options.Validate().ok());
  is_corridor_.assign(labels.max_label() + 1, 0);
  for (const uint32_t l : corridor_labels) {
    if (l < is_corridor_.size()) is_corridor_[l] = 1;
  }
  // Cells this far from every wall have every chord at least the passage width.
  const GridGeometry& g = grid.geometry();
  is_wide_.assign(wall_distance_.size(), 0);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const CellIndex c{x, y};
      const size_t i = g.Index(c);
      if (!grid.IsFree(c)) continue;
      is_wide_[i] = wall_distance_[i] >= 0.5 * options.min_passage_width_m || InWidePassage(c) ? 1 : 0;
    }
  }
}

bool JunctionTruth::InCorridor(CellIndex c) const {
  if (!grid_.IsFree(c)) return false;
  const uint32_t l = labels_.LabelAt(c);
  return l == 0 || (l < is_corridor_.size() && is_corridor_[l] != 0);
}

bool JunctionTruth::InCorridorLabel(CellIndex c) const {
  const uint32_t l = labels_.LabelAt(c);
  return l != 0 && l < is_corridor_.size() && is_corridor_[l] != 0;
}

bool JunctionTruth::Passable(CellIndex c) const {
  if (!grid_.IsFree(c)) return false;
  const uint32_t l = labels_.LabelAt(c);
  if (l != 0 && l < is_corridor_.size() && is_corridor_[l] != 0) return true;
  return is_wide_[grid_.geometry().Index(c)] != 0;
}

bool JunctionTruth::InWidePassage(CellIndex c) const {
  const double width = options_.min_passage_width_m;
  const double res = grid_.resolution();
  const Eigen::Vector2d centre = grid_.CellToWorld(c);
  for (int k = 0; k < kChordDirections; ++k) {
    const double a = k * std::numbers::pi / kChordDirections;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double chord = res;  // the cell itself
    for (const double sign : {1.0, -1.0}) {
      for (double t = res; chord < width; t += res) {
        if (!grid_.IsFree(grid_.WorldToCell(centre + sign * t * d))) break;
        chord += res;
      }
    }
    if (chord < width) return false;
  }
  return true;
}

double JunctionTruth::Reach(const Eigen::Vector2d& p, double angle, double limit) const {
  const double step = 0.5 * grid_.resolution();
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  double door_start = -1.0;  // where the ray entered free cells that are not passable
  for (double t = step; t <= limit; t += step) {
    const CellIndex c = grid_.WorldToCell(p + t * d);
    if (Passable(c)) {
      // Past a door only into a corridor: a room's door leads into a room.
      if (door_start >= 0.0 && !InCorridorLabel(c)) return door_start - step;
      door_start = -1.0;
      continue;
    }
    if (!grid_.IsFree(c)) return (door_start >= 0.0 ? door_start : t) - step;
    if (door_start < 0.0) door_start = t;
    if (t - door_start > options_.corridor_door_m) return door_start - step;
  }
  return door_start >= 0.0 ? door_start - step : limit;
}

Eigen::Vector2d JunctionTruth::ProbeOrigin(const Eigen::Vector2d& position) const {
  const CellIndex centre = grid_.WorldToCell(position);
  const int radius = static_cast<int>(options_.centre_search_m / grid_.resolution());
  const double res = grid_.resolution();
  Eigen::Vector2d best = position;
  double best_score = -std::numeric_limits<double>::infinity();
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const CellIndex c{centre.x + dx, centre.y + dy};
      if (dx * dx + dy * dy > radius * radius || !InCorridor(c) || labels_.LabelAt(c) == 0) continue;
      const double offset = std::sqrt(static_cast<double>(dx * dx + dy * dy)) * res;
      const double score = wall_distance_[grid_.geometry().Index(c)] - kOffsetPenalty * offset;
      if (score > best_score) {
        best_score = score;
        best = grid_.CellToWorld(c);
      }
    }
  }
  return best;
}

core::JunctionType JunctionTruth::At(uint32_t room_label, const Eigen::Vector2d& position) const {
  return Probe(room_label, position).type;
}

JunctionProbe JunctionTruth::Probe(uint32_t room_label, const Eigen::Vector2d& pose_position) const {
  JunctionProbe probe;
  probe.origin = pose_position;
  if (room_label == 0 || room_label >= is_corridor_.size() || !is_corridor_[room_label]) return probe;
  const JunctionTruthOptions& options = options_;
  const Eigen::Vector2d position = ProbeOrigin(pose_position);
  probe.origin = position;
  const CellIndex origin = grid_.WorldToCell(position);
  const double width = grid_.IsFree(origin) ? 2.0 * wall_distance_[grid_.geometry().Index(origin)] : 0.0;
  const double radius = std::max(options.probe_radius_m, options.probe_width_factor * width);
  const double depth = options.outlet_depth_factor * radius;
  const int n = options.num_rays;
  const double ray_deg = 360.0 / n;
  std::vector<bool> open(static_cast<size_t>(n));
  std::vector<bool> deep(static_cast<size_t>(n));
  int open_count = 0;
  for (int i = 0; i < n; ++i) {
    const double reach = Reach(position, i * ray_deg * kDegree, depth);
    open[static_cast<size_t>(i)] = reach >= radius;
    deep[static_cast<size_t>(i)] = reach >= depth;
    open_count += open[static_cast<size_t>(i)] ? 1 : 0;
  }
  if (open_count == 0 || open_count == n) return probe;

  // Walk the circle from a closed ray so no open sector is split at the start.
  int start = 0;
  while (open[static_cast<size_t>(start)]) ++start;
  std::vector<OutletSector> outlets;
  int run = 0;
  bool run_is_deep = false;
  for (int k = 1; k <= n; ++k) {
    const int i = (start + k) % n;
    if (open[static_cast<size_t>(i)]) {
      ++run;
      run_is_deep = run_is_deep || deep[static_cast<size_t>(i)];
      continue;
    }
    if (run > 0 && run_is_deep && run * ray_deg >= options.min_outlet_deg) outlets.push_back({i - run, run});
    run = 0;
    run_is_deep = false;
  }
  for (const OutletSector& outlet : outlets) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int k = 0; k < outlet.count; ++k) {
      const int ray = outlet.first + k;
      if (!deep[static_cast<size_t>((ray + n) % n)]) continue;
      sum += Eigen::Vector2d(std::cos(ray * ray_deg * kDegree), std::sin(ray * ray_deg * kDegree));
    }
    probe.outlet_directions_rad.push_back(std::atan2(sum.y(), sum.x()));
  }
  probe.type = OutletType(outlets, deep, ray_deg);
  return probe;
}

core::JunctionType JunctionTruth::OutletType(const std::vector<OutletSector>& outlets, const std::vector<bool>& deep,
                                             double ray_deg) const {
  const int n = static_cast<int>(deep.size());
  switch (outlets.size()) {
    case 0: return core::JunctionType::kNone;
    case 1: return outlets[0].count * ray_deg > kOpenSpaceDeg ? core::JunctionType::kNone : core::JunctionType::kEnd;
    case 2: {
      // Straight when some deep ray of one outlet is (nearly) opposite a deep ray of the other:
      // sectors need not be symmetric, so their centres would not do.
      double best = 180.0;
      for (int a = 0; a < outlets[0].count; ++a) {
        for (int b = 0; b < outlets[1].count; ++b) {
          const int ra = outlets[0].first + a, rb = outlets[1].first + b;
          // Only rays that go deep say where an outlet leads; the rest may be a pocket beside it.
          if (!deep[static_cast<size_t>((ra + n) % n)] || !deep[static_cast<size_t>((rb + n) % n)]) continue;
          const double between = std::abs(AngleDifference(ra * ray_deg * kDegree, rb * ray_deg * kDegree));
          best = std::min(best, 180.0 - between / kDegree);
        }
      }
      return best <= options_.straight_tolerance_deg ? core::JunctionType::kNone : core::JunctionType::kL;
    }
    case 3: return core::JunctionType::kT;
    default: return core::JunctionType::kCross;
  }
}

}  // namespace placegraph::sim
