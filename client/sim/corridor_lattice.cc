#include "client/sim/corridor_lattice.h"

#include <cassert>

namespace placegraph::sim {
namespace {

constexpr int kMaxAttempts = 200;

// Splits `total` cells over block and corridor spans: corridors get exactly
// `corridor_cells`, blocks share the rest in proportion to jittered base sizes
// (outer blocks one room row, inner blocks two).
void LayOutAxis(Span interior, int lines, int corridor_cells, int room_depth_cells, double jitter, Rng& rng,
                std::vector<Span>& blocks, std::vector<Span>& corridors) {
  const int block_cells = interior.size() - lines * corridor_cells;
  std::vector<double> weights(static_cast<size_t>(lines) + 1);
  double sum = 0.0;
  for (size_t k = 0; k < weights.size(); ++k) {
    const double base = (k == 0 || k + 1 == weights.size()) ? room_depth_cells : 2.0 * room_depth_cells;
    weights[k] = base * (1.0 + jitter * (2.0 * rng.UniformDouble() - 1.0));
    sum += weights[k];
  }
  std::vector<int> sizes(weights.size());
  int used = 0;
  for (size_t k = 0; k < weights.size(); ++k) {
    sizes[k] = static_cast<int>(block_cells * weights[k] / sum);
    used += sizes[k];
  }
  for (size_t k = 0; used < block_cells; k = (k + 1) % sizes.size(), ++used) ++sizes[k];

  blocks.clear();
  corridors.clear();
  int at = interior.begin;
  for (size_t k = 0; k < sizes.size(); ++k) {
    blocks.push_back({at, at + sizes[k]});
    at += sizes[k];
    if (k + 1 < sizes.size()) {
      corridors.push_back({at, at + corridor_cells});
      at += corridor_cells;
    }
  }
  assert(at == interior.end);
}

bool IsConnected(const CorridorLattice& l) {
  const int nx = l.nx();
  const int ny = l.ny();
  std::vector<uint8_t> seen(static_cast<size_t>(nx * ny), 0);
  std::vector<std::pair<int, int>> stack{{0, 0}};  // a ring corner: always on the network
  seen[0] = 1;
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const auto visit = [&](bool edge, int a, int b) {
      if (edge && !seen[static_cast<size_t>(b * nx + a)]) {
        seen[static_cast<size_t>(b * nx + a)] = 1;
        stack.push_back({a, b});
      }
    };
    visit(l.HasHorizontal(i, j), i + 1, j);
    visit(l.HasHorizontal(i - 1, j), i - 1, j);
    visit(l.HasVertical(i, j), i, j + 1);
    visit(l.HasVertical(i, j - 1), i, j - 1);
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (l.Degree(i, j) > 0 && !seen[static_cast<size_t>(j * nx + i)]) return false;
    }
  }
  return true;
}

// Inner block (bi, bj) lies between columns bi-1, bi and rows bj-1, bj.
bool EveryInnerBlockTouchesACorridor(const CorridorLattice& l) {
  for (int bj = 1; bj < l.ny(); ++bj) {
    for (int bi = 1; bi < l.nx(); ++bi) {
      if (!l.HasHorizontal(bi - 1, bj - 1) && !l.HasHorizontal(bi - 1, bj) && !l.HasVertical(bi - 1, bj - 1) &&
          !l.HasVertical(bi, bj - 1)) {
        return false;
      }
    }
  }
  return true;
}

bool HasEveryJunctionType(const CorridorLattice& l) {
  bool seen[5] = {false, false, false, false, false};
  for (int j = 0; j < l.ny(); ++j)
    for (int i = 0; i < l.nx(); ++i) seen[static_cast<int>(l.TypeAt(i, j))] = true;
  return seen[static_cast<int>(core::JunctionType::kEnd)] && seen[static_cast<int>(core::JunctionType::kL)] &&
         seen[static_cast<int>(core::JunctionType::kT)] && seen[static_cast<int>(core::JunctionType::kCross)];
}

}  // namespace

bool CorridorLattice::HasHorizontal(int i, int j) const {
  if (i < 0 || j < 0 || i >= nx() - 1 || j >= ny()) return false;
  return horizontal[static_cast<size_t>(j * (nx() - 1) + i)] != 0;
}

bool CorridorLattice::HasVertical(int i, int j) const {
  if (i < 0 || j < 0 || i >= nx() || j >= ny() - 1) return false;
  return vertical[static_cast<size_t>(j * nx() + i)] != 0;
}

void CorridorLattice::SetHorizontal(int i, int j, bool present) {
  assert(i >= 0 && j >= 0 && i < nx() - 1 && j < ny());
  horizontal[static_cast<size_t>(j * (nx() - 1) + i)] = present ? 1 : 0;
}

void CorridorLattice::SetVertical(int i, int j, bool present) {
  assert(i >= 0 && j >= 0 && i < nx() && j < ny() - 1);
  vertical[static_cast<size_t>(j * nx() + i)] = present ? 1 : 0;
}

int CorridorLattice::Degree(int i, int j) const {
  return HasHorizontal(i, j) + HasHorizontal(i - 1, j) + HasVertical(i, j) + HasVertical(i, j - 1);
}

core::JunctionType CorridorLattice::TypeAt(int i, int j) const {
  switch (Degree(i, j)) {
    case 1:
      return core::JunctionType::kEnd;
    case 2: {
      const bool horizontal_through = HasHorizontal(i, j) && HasHorizontal(i - 1, j);
      const bool vertical_through = HasVertical(i, j) && HasVertical(i, j - 1);
      return horizontal_through || vertical_through ? core::JunctionType::kNone : core::JunctionType::kL;
    }
    case 3:
      return core::JunctionType::kT;
    case 4:
      return core::JunctionType::kCross;
    default:
      return core::JunctionType::kNone;
  }
}

int CorridorLinesThatFit(int interior_cells, int corridor_cells, int room_depth_cells) {
  return interior_cells / (corridor_cells + 2 * room_depth_cells);
}

Result<CorridorLattice> DrawCorridorLattice(const LatticeParams& p, Rng& rng) {
  const int nx = CorridorLinesThatFit(p.interior_x.size(), p.corridor_cells, p.room_depth_cells);
  const int ny = CorridorLinesThatFit(p.interior_y.size(), p.corridor_cells, p.room_depth_cells);
  if (nx < 3 || ny < 3 || (nx - 2) * (ny - 2) < 2) {
    return InvalidArgument("the building fits " + std::to_string(nx) + "x" + std::to_string(ny) +
                           " corridor lines; at least 3 each way and two inner junctions are needed");
  }
  CorridorLattice l;
  LayOutAxis(p.interior_x, nx, p.corridor_cells, p.room_depth_cells, p.block_jitter, rng, l.column_blocks, l.columns);
  LayOutAxis(p.interior_y, ny, p.corridor_cells, p.room_depth_cells, p.block_jitter, rng, l.row_blocks, l.rows);

  std::vector<std::pair<int, int>> inner;
  for (int j = 1; j + 1 < ny; ++j)
    for (int i = 1; i + 1 < nx; ++i) inner.push_back({i, j});

  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    l.horizontal.assign(static_cast<size_t>((nx - 1) * ny), 0);
    l.vertical.assign(static_cast<size_t>(nx * (ny - 1)), 0);
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i + 1 < nx; ++i) {
        l.SetHorizontal(i, j, j == 0 || j == ny - 1 || rng.Bernoulli(p.interior_edge_probability));
      }
    }
    for (int j = 0; j + 1 < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        l.SetVertical(i, j, i == 0 || i == nx - 1 || rng.Bernoulli(p.interior_edge_probability));
      }
    }
    const size_t cross_at = static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(inner.size()) - 1));
    size_t end_at = static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(inner.size()) - 2));
    if (end_at >= cross_at) ++end_at;
    const auto [ci, cj] = inner[cross_at];
    const auto [ei, ej] = inner[end_at];

    // The dead end keeps one edge: to the cross when they are neighbours (the cross
    // needs that edge anyway), else a random one.
    const std::pair<int, int> neighbours[4] = {{ei + 1, ej}, {ei - 1, ej}, {ei, ej + 1}, {ei, ej - 1}};
    int keep = static_cast<int>(rng.UniformInt(0, 3));
    for (int k = 0; k < 4; ++k) {
      if (neighbours[k] == std::pair{ci, cj}) keep = k;
    }
    l.SetHorizontal(ei, ej, keep == 0);
    l.SetHorizontal(ei - 1, ej, keep == 1);
    l.SetVertical(ei, ej, keep == 2);
    l.SetVertical(ei, ej - 1, keep == 3);
    l.SetHorizontal(ci, cj, true);
    l.SetHorizontal(ci - 1, cj, true);
    l.SetVertical(ci, cj, true);
    l.SetVertical(ci, cj - 1, true);

    if (IsConnected(l) && EveryInnerBlockTouchesACorridor(l) && HasEveryJunctionType(l)) return l;
  }
  return Internal("no connected corridor network found in " + std::to_string(kMaxAttempts) + " draws");
}

}  // namespace placegraph::sim
