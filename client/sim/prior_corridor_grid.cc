#include "client/sim/prior_corridor_grid.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include "client/sim/rng.h"
#include "service/core/junction_graph.h"

namespace placegraph::sim {
namespace {

// Neighbours of each junction by corridor, as junction indices.
std::vector<std::vector<size_t>> Neighbours(const core::ImportPriorRequest& grid) {
  std::vector<std::vector<size_t>> out(grid.junctions.size());
  for (const core::PriorCorridor& c : grid.corridors) {
    out[c.from_index].push_back(c.to_index);
    out[c.to_index].push_back(c.from_index);
  }
  return out;
}

double Heading(const core::PriorJunction& from, const core::PriorJunction& to) {
  return std::atan2(to.y - from.y, to.x - from.x);
}

// In (-π, π].
double Wrapped(double angle) {
  while (angle > std::numbers::pi) angle -= 2 * std::numbers::pi;
  while (angle <= -std::numbers::pi) angle += 2 * std::numbers::pi;
  return angle;
}

const core::PriorCorridor* CorridorBetween(const core::ImportPriorRequest& grid, size_t a, size_t b) {
  for (const core::PriorCorridor& c : grid.corridors) {
    if ((c.from_index == a && c.to_index == b) || (c.from_index == b && c.to_index == a)) return &c;
  }
  return nullptr;
}

}  // namespace

core::ImportPriorRequest MakePriorCorridorGrid(const std::string& map_id, const PriorGridOptions& options) {
  Rng rng(options.seed);
  std::vector<double> xs{0}, ys{0};
  for (int i = 1; i < options.columns; ++i) xs.push_back(xs.back() + rng.Uniform(options.min_spacing_m, options.max_spacing_m));
  for (int j = 1; j < options.rows; ++j) ys.push_back(ys.back() + rng.Uniform(options.min_spacing_m, options.max_spacing_m));
  const auto index = [&](int i, int j) { return static_cast<size_t>(j * options.columns + i); };
  // Corridors between lattice neighbours; the outer ring always stands, so every junction has one.
  std::vector<std::pair<size_t, size_t>> corridors;
  for (int j = 0; j < options.rows; ++j) {
    for (int i = 0; i < options.columns; ++i) {
      const bool ring_row = j == 0 || j == options.rows - 1, ring_column = i == 0 || i == options.columns - 1;
      if (i + 1 < options.columns && (ring_row || !rng.Bernoulli(options.missing_edge_probability))) {
        corridors.push_back({index(i, j), index(i + 1, j)});
      }
      if (j + 1 < options.rows && (ring_column || !rng.Bernoulli(options.missing_edge_probability))) {
        corridors.push_back({index(i, j), index(i, j + 1)});
      }
    }
  }
  // A lattice point every corridor around it was walled off from is no junction: renumber the rest.
  std::vector<bool> used(static_cast<size_t>(options.columns * options.rows), false);
  for (const auto& [a, b] : corridors) used[a] = used[b] = true;
  std::vector<size_t> renumbered(used.size());
  core::ImportPriorRequest grid;
  grid.map_id = map_id;
  grid.source = "prior corridor grid (seed " + std::to_string(options.seed) + ")";
  for (int j = 0; j < options.rows; ++j) {
    for (int i = 0; i < options.columns; ++i) {
      if (!used[index(i, j)]) continue;
      renumbered[index(i, j)] = grid.junctions.size();
      grid.junctions.push_back({core::JunctionType::kNone, xs[i], ys[j]});
    }
  }
  for (auto& [a, b] : corridors) {
    a = renumbered[a];
    b = renumbered[b];
  }
  for (const auto& [a, b] : corridors) {
    // Walked lengths run up to 10 % over the straight line, so no two corridors measure the same.
    const double straight = std::hypot(grid.junctions[b].x - grid.junctions[a].x, grid.junctions[b].y - grid.junctions[a].y);
    const double length = straight * rng.Uniform(1.0, 1.0 + options.length_excess);
    grid.corridors.push_back({static_cast<uint32_t>(a), static_cast<uint32_t>(b), length, 2.0});
  }
  const std::vector<std::vector<size_t>> neighbours = Neighbours(grid);
  for (size_t n = 0; n < grid.junctions.size(); ++n) {
    const std::vector<size_t>& near = neighbours[n];
    core::JunctionType& type = grid.junctions[n].type;
    if (near.size() == 1) type = core::JunctionType::kEnd;
    if (near.size() == 3) type = core::JunctionType::kT;
    if (near.size() == 4) type = core::JunctionType::kCross;
    if (near.size() == 2) {
      const double turn = Wrapped(Heading(grid.junctions[n], grid.junctions[near[0]]) -
                                  Heading(grid.junctions[n], grid.junctions[near[1]]));
      type = std::abs(std::abs(turn) - std::numbers::pi) < 0.1 ? core::JunctionType::kT : core::JunctionType::kL;
    }
  }
  return grid;
}

uint64_t PriorJunctionId(size_t index) { return core::kPriorIdBase + 1 + index; }

std::vector<size_t> RandomWalk(const core::ImportPriorRequest& grid, int edges, uint64_t seed) {
  Rng rng(seed);
  const std::vector<std::vector<size_t>> neighbours = Neighbours(grid);
  std::vector<size_t> walk{static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(grid.junctions.size()) - 1))};
  while (static_cast<int>(walk.size()) <= edges) {
    std::vector<size_t> next;
    for (size_t n : neighbours[walk.back()]) {
      if (walk.size() < 2 || n != walk[walk.size() - 2]) next.push_back(n);
    }
    if (next.empty()) break;
    walk.push_back(next[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(next.size()) - 1))]);
  }
  return walk;
}

core::LocalizeRequest ObserveWalk(const core::ImportPriorRequest& grid, const std::vector<size_t>& walk) {
  core::LocalizeRequest request;
  request.map_id = grid.map_id;
  request.first_node_detected = true;
  request.first_junction = grid.junctions[walk.front()].type;
  for (size_t k = 1; k < walk.size(); ++k) {
    const core::PriorCorridor* corridor = CorridorBetween(grid, walk[k - 1], walk[k]);
    assert(corridor != nullptr && "a walk goes along corridors");
    core::ObservedStep step;
    step.junction = grid.junctions[walk[k]].type;
    step.travelled_m = static_cast<float>(corridor->length_m);
    if (k + 1 < walk.size()) {
      const double in = Heading(grid.junctions[walk[k - 1]], grid.junctions[walk[k]]);
      const double out = Heading(grid.junctions[walk[k]], grid.junctions[walk[k + 1]]);
      step.turn_rad = static_cast<float>(Wrapped(out - in));
    }
    request.steps.push_back(step);
  }
  return request;
}

}  // namespace placegraph::sim
