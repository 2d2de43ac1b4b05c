// The corridor network of a generated building: junction nodes on a lattice of corridor
// columns and rows, with the corridor edges between them. building_generator.cc draws it.
#ifndef PLACEGRAPH_CLIENT_SIM_CORRIDOR_LATTICE_H_
#define PLACEGRAPH_CLIENT_SIM_CORRIDOR_LATTICE_H_

#include <cstdint>
#include <vector>

#include "client/sim/rng.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::sim {

// A half-open run of cells [begin, end) along one axis.
struct Span {
  int begin = 0;
  int end = 0;
  int size() const { return end - begin; }
};

// Along each axis the interior alternates room blocks and corridors:
// block 0 (against the outer wall), corridor 0, block 1, ..., corridor n-1, block n.
// Node (i, j) sits where corridor column i crosses corridor row j.
struct CorridorLattice {
  std::vector<Span> column_blocks;  // nx + 1 spans along x
  std::vector<Span> columns;        // nx corridor spans along x
  std::vector<Span> row_blocks;     // ny + 1 spans along y
  std::vector<Span> rows;           // ny corridor spans along y
  std::vector<uint8_t> horizontal;  // edge (i, j)-(i+1, j) at [j * (nx - 1) + i]
  std::vector<uint8_t> vertical;    // edge (i, j)-(i, j+1) at [j * nx + i]

  int nx() const { return static_cast<int>(columns.size()); }
  int ny() const { return static_cast<int>(rows.size()); }
  // False for edges outside the lattice, so callers can ask about any neighbour.
  bool HasHorizontal(int i, int j) const;
  bool HasVertical(int i, int j) const;
  void SetHorizontal(int i, int j, bool present);
  void SetVertical(int i, int j, bool present);
  int Degree(int i, int j) const;
  // END for degree 1, L for two perpendicular edges, T for 3, CROSS for 4, else NONE.
  core::JunctionType TypeAt(int i, int j) const;
};

struct LatticeParams {
  Span interior_x;                  // cells inside the outer walls
  Span interior_y;
  int corridor_cells = 40;
  int room_depth_cells = 90;        // depth of one row of rooms; inner blocks hold two
  double block_jitter = 0.2;        // each block's share varies by up to this fraction
  double interior_edge_probability = 0.6;  // chance of each corridor edge off the ring
};

// How many corridor columns fit `interior_cells` (each needs a corridor and two room rows).
int CorridorLinesThatFit(int interior_cells, int corridor_cells, int room_depth_cells);

// Draws a network: the outer ring of corridors is always there (every room along the
// outer walls faces it), inner edges are random, one inner node is forced to a cross and
// another to a dead end. Redraws until every node with an edge is connected, every inner
// block touches a corridor and END, L, T and CROSS all occur; INTERNAL if that never
// happens. INVALID_ARGUMENT when fewer than two inner nodes fit.
Result<CorridorLattice> DrawCorridorLattice(const LatticeParams& params, Rng& rng);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_CORRIDOR_LATTICE_H_
