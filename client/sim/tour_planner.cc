#include "client/sim/tour_planner.h"

#include <algorithm>
#include <limits>

#include "client/sim/rng.h"

namespace placegraph::sim {
namespace {

constexpr uint64_t kStartStream = 1;
constexpr uint64_t kOrderStream = 2;
constexpr uint64_t kPaddingStream = 3;
constexpr uint64_t kRevisitStream = 4;

// Cell indices of the largest 4-connected traversable region (8-connected moves without
// corner cutting reach exactly these), lowest first index on ties, ascending.
std::vector<size_t> LargestRegion(const PathPlanner& planner) {
  const GridGeometry& g = planner.geometry();
  const std::vector<uint8_t>& traversable = planner.traversable();
  std::vector<uint8_t> seen(g.num_cells(), 0);
  std::vector<size_t> best, region, stack;
  for (size_t seed = 0; seed < g.num_cells(); ++seed) {
    if (!traversable[seed] || seen[seed]) continue;
    region.clear();
    stack.assign(1, seed);
    seen[seed] = 1;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      region.push_back(i);
      const CellIndex c = g.CellAt(i);
      for (const CellIndex n : FourNeighbours(c)) {
        if (!planner.IsTraversable(n)) continue;
        const size_t j = g.Index(n);
        if (!seen[j]) {
          seen[j] = 1;
          stack.push_back(j);
        }
      }
    }
    if (region.size() > best.size()) best.swap(region);
  }
  std::sort(best.begin(), best.end());
  return best;
}

// Per label, the region cell nearest to the centroid of the label's region cells.
std::vector<std::pair<uint32_t, size_t>> RoomGoals(const World& world, const std::vector<size_t>& region) {
  const GridGeometry& g = world.grid.geometry();
  const uint32_t max_label = world.labels.max_label();
  std::vector<Eigen::Vector2d> sum(max_label + 1, Eigen::Vector2d::Zero());
  std::vector<size_t> count(max_label + 1, 0);
  for (const size_t i : region) {
    const uint32_t l = world.labels.labels()[i];
    const CellIndex c = g.CellAt(i);
    sum[l] += Eigen::Vector2d(c.x, c.y);
    ++count[l];
  }
  std::vector<double> best_distance(max_label + 1, std::numeric_limits<double>::infinity());
  std::vector<size_t> best_cell(max_label + 1, 0);
  for (const size_t i : region) {
    const uint32_t l = world.labels.labels()[i];
    const CellIndex c = g.CellAt(i);
    const double d = (Eigen::Vector2d(c.x, c.y) - sum[l] / static_cast<double>(count[l])).squaredNorm();
    if (d < best_distance[l]) {
      best_distance[l] = d;
      best_cell[l] = i;
    }
  }
  std::vector<std::pair<uint32_t, size_t>> goals;
  for (uint32_t l = 1; l <= max_label; ++l) {
    if (count[l] > 0) goals.push_back({l, best_cell[l]});
  }
  return goals;
}

}  // namespace

Status TourOptions::Validate() const {
  if (num_robots < 1) return InvalidArgument("num_robots must be >= 1");
  if (min_goals_per_robot < 0) return InvalidArgument("min_goals_per_robot must be >= 0");
  if (revisits_per_robot < 0) return InvalidArgument("revisits_per_robot must be >= 0");
  return planner.Validate();
}

Result<TourPlan> PlanTours(const World& world, const TourOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  const PathPlanner planner(world.grid, options.planner);
  const GridGeometry& g = world.grid.geometry();
  const std::vector<size_t> region = LargestRegion(planner);
  if (region.empty()) {
    return FailedPrecondition("world '" + world.name + "' has no cell a robot of radius " +
                              std::to_string(options.planner.robot_radius_m) + " m fits in");
  }
  const auto random_cell = [&](Rng& rng) {
    return region[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(region.size()) - 1))];
  };

  TourPlan plan;
  std::vector<std::pair<uint32_t, size_t>> goals = RoomGoals(world, region);
  std::vector<uint8_t> reachable(world.labels.max_label() + 1, 0);
  for (const auto& [label, cell] : goals) reachable[label] = 1;
  for (uint32_t l = 1; l < reachable.size(); ++l) {
    if (!reachable[l]) plan.unreachable_rooms.push_back(l);
  }

  const Rng root(options.seed);
  Rng start_rng = root.Fork(kStartStream);
  Rng order_rng = root.Fork(kOrderStream);
  Rng padding_rng = root.Fork(kPaddingStream);
  Rng revisit_rng = root.Fork(kRevisitStream);
  order_rng.Shuffle(goals);
  plan.tours.resize(static_cast<size_t>(options.num_robots));
  for (Tour& tour : plan.tours) tour.start = g.CellToWorld(g.CellAt(random_cell(start_rng)));
  for (size_t k = 0; k < goals.size(); ++k) {
    Tour& tour = plan.tours[k % plan.tours.size()];
    tour.goals.push_back(g.CellToWorld(g.CellAt(goals[k].second)));
    tour.goal_labels.push_back(goals[k].first);
  }
  for (Tour& tour : plan.tours) {
    while (tour.goals.size() < static_cast<size_t>(options.min_goals_per_robot)) {
      const size_t cell = random_cell(padding_rng);
      tour.goals.push_back(g.CellToWorld(g.CellAt(cell)));
      tour.goal_labels.push_back(world.labels.labels()[cell]);
    }
    // Revisits come from every robot's rooms, so robots also enter places others made.
    for (int k = 0; k < options.revisits_per_robot && !goals.empty(); ++k) {
      const auto& [label, cell] =
          goals[static_cast<size_t>(revisit_rng.UniformInt(0, static_cast<int64_t>(goals.size()) - 1))];
      if (!tour.goal_labels.empty() && tour.goal_labels.back() == label) continue;  // already there
      tour.goals.push_back(g.CellToWorld(g.CellAt(cell)));
      tour.goal_labels.push_back(label);
    }
    tour.path.assign(1, tour.start);
    for (const Eigen::Vector2d& goal : tour.goals) {
      Result<std::vector<Eigen::Vector2d>> leg = planner.Plan(tour.path.back(), goal);
      if (!leg.ok()) return Internal("tour leg in one connected region failed: " + leg.status().message());
      tour.path.insert(tour.path.end(), leg->begin() + 1, leg->end());
    }
  }
  return plan;
}

}  // namespace placegraph::sim
