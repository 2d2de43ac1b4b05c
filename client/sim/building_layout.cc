#include "client/sim/building_layout.h"

#include <algorithm>

namespace placegraph::sim {
namespace {

int Mid(const Span& s) { return s.begin + s.size() / 2; }

class LayoutBuilder {
 public:
  LayoutBuilder(const CorridorLattice& lattice, const Rect& interior, const LayoutParams& params, Rng& rng)
      : l_(lattice), p_(params), rng_(rng) {
    out_.interior = interior;
  }

  BuildingLayout Build() {
    AddCorridors();
    for (int bj = 0; bj <= l_.ny(); ++bj) {
      for (int bi = 0; bi <= l_.nx(); ++bi) FillBlock(bi, bj);
    }
    return std::move(out_);
  }

 private:
  void AddCorridors() {
    for (int j = 0; j < l_.ny(); ++j) {
      for (int i = 0; i < l_.nx(); ++i) {
        const Span& cx = l_.columns[static_cast<size_t>(i)];
        const Span& cy = l_.rows[static_cast<size_t>(j)];
        if (l_.Degree(i, j) > 0) out_.corridors.push_back({cx.begin, cy.begin, cx.end, cy.end});
        if (l_.HasHorizontal(i, j)) {
          out_.corridors.push_back({cx.end, cy.begin, l_.columns[static_cast<size_t>(i) + 1].begin, cy.end});
        }
        if (l_.HasVertical(i, j)) {
          out_.corridors.push_back({cx.begin, cy.end, cx.end, l_.rows[static_cast<size_t>(j) + 1].begin});
        }
      }
    }
  }

  bool IsCorridor(int x, int y) const {
    return std::any_of(out_.corridors.begin(), out_.corridors.end(), [&](const Rect& r) { return r.Contains(x, y); });
  }

  // Block (bi, bj) lies between corridor columns bi-1, bi and rows bj-1, bj. A side
  // without a corridor edge reaches to the middle of the corridor line it would have had.
  void FillBlock(int bi, int bj) {
    const int nx = l_.nx();
    const int ny = l_.ny();
    const bool rim_x = bi == 0 || bi == nx;
    const bool rim_y = bj == 0 || bj == ny;
    if (rim_x && rim_y) return;  // building corners belong to the rim blocks beside them
    const bool left = l_.HasVertical(bi - 1, bj - 1);
    const bool right = l_.HasVertical(bi, bj - 1);
    const bool bottom = l_.HasHorizontal(bi - 1, bj - 1);
    const bool top = l_.HasHorizontal(bi - 1, bj);
    Rect r{l_.column_blocks[static_cast<size_t>(bi)].begin, l_.row_blocks[static_cast<size_t>(bj)].begin,
           l_.column_blocks[static_cast<size_t>(bi)].end, l_.row_blocks[static_cast<size_t>(bj)].end};
    if (bi > 0 && !left) r.x0 = Mid(l_.columns[static_cast<size_t>(bi) - 1]);
    if (bi < nx && !right) r.x1 = Mid(l_.columns[static_cast<size_t>(bi)]);
    if (bj > 0 && !bottom) r.y0 = Mid(l_.rows[static_cast<size_t>(bj) - 1]);
    if (bj < ny && !top) r.y1 = Mid(l_.rows[static_cast<size_t>(bj)]);
    // The rims along the bottom and top walls run into the corners; those along the left
    // and right walls stop at the first and last corridor row.
    if (rim_y && bi == 1) r.x0 = out_.interior.x0;
    if (rim_y && bi == nx - 1) r.x1 = out_.interior.x1;
    if (rim_x && bj == 1) r.y0 = l_.rows.front().begin;
    if (rim_x && bj == ny - 1) r.y1 = l_.rows.back().end;

    if (top || bottom) {
      if (top && bottom) {
        const int h = r.y1 - r.y0;
        const int split = r.y0 + h / 2 + static_cast<int>(rng_.UniformInt(-h / 10, h / 10));
        FillStrip({r.x0, r.y0, r.x1, split}, Side::kBottom);
        FillStrip({r.x0, split, r.x1, r.y1}, Side::kTop);
      } else {
        FillStrip(r, top ? Side::kTop : Side::kBottom);
      }
    } else if (left || right) {
      if (left && right) {
        const int w = r.x1 - r.x0;
        const int split = r.x0 + w / 2 + static_cast<int>(rng_.UniformInt(-w / 10, w / 10));
        FillStrip({r.x0, r.y0, split, r.y1}, Side::kLeft);
        FillStrip({split, r.y0, r.x1, r.y1}, Side::kRight);
      } else {
        FillStrip(r, right ? Side::kRight : Side::kLeft);
      }
    }
    // A block with no corridor at all stays solid; DrawCorridorLattice avoids them.
  }

  // The longest run of corridor cells just outside `side` of `strip`, along the side.
  Span FrontageRun(const Rect& strip, Side side) const {
    const bool along_x = side == Side::kTop || side == Side::kBottom;
    const int a = along_x ? strip.x0 : strip.y0;
    const int b = along_x ? strip.x1 : strip.y1;
    const int outside = side == Side::kTop ? strip.y1 : side == Side::kBottom ? strip.y0 - 1
                      : side == Side::kRight ? strip.x1 : strip.x0 - 1;
    Span best, run{a, a};
    for (int t = a; t <= b; ++t) {
      const bool corridor = t < b && (along_x ? IsCorridor(t, outside) : IsCorridor(outside, t));
      if (corridor) {
        if (run.size() == 0) run.begin = t;
        run.end = t + 1;
      } else {
        if (run.size() > best.size()) best = run;
        run = {t + 1, t + 1};
      }
    }
    return best;
  }

  void FillStrip(const Rect& strip, Side side) {
    const bool along_x = side == Side::kTop || side == Side::kBottom;
    const Span length = along_x ? Span{strip.x0, strip.x1} : Span{strip.y0, strip.y1};
    const Span run = FrontageRun(strip, side);
    if (run.size() == 0) return;

    std::vector<Span> pieces;
    int at = length.begin;
    while (length.end - at > p_.max_room_cells) {
      int w = static_cast<int>(rng_.UniformInt(p_.min_room_cells, p_.max_room_cells));
      if (length.end - at - w < p_.min_room_cells) w = length.end - at - p_.min_room_cells;
      if (w < p_.min_room_cells) break;
      pieces.push_back({at, at + w});
      at += w;
    }
    pieces.push_back({at, length.end});

    // A room needs enough corridor frontage for its door; rooms at the strip's ends that
    // lack it join their neighbour.
    const int margin = p_.wall_cells + 1;
    const auto overlap = [&](const Span& s) { return Span{std::max(s.begin, run.begin), std::min(s.end, run.end)}; };
    const auto fits = [&](const Span& s) { return overlap(s).size() >= p_.door_cells + 2 * margin; };
    while (pieces.size() > 1 && !fits(pieces.front())) {
      pieces[1].begin = pieces[0].begin;
      pieces.erase(pieces.begin());
    }
    while (pieces.size() > 1 && !fits(pieces.back())) {
      pieces[pieces.size() - 2].end = pieces.back().end;
      pieces.pop_back();
    }

    for (const Span& piece : pieces) {
      PlannedRoom room;
      room.rect = along_x ? Rect{piece.begin, strip.y0, piece.end, strip.y1}
                          : Rect{strip.x0, piece.begin, strip.x1, piece.end};
      room.door_side = side;
      const Span o = overlap(piece);
      const int lo = o.begin + margin;
      const int hi = o.end - margin - p_.door_cells;
      if (hi >= lo) {
        const int d = static_cast<int>(rng_.UniformInt(lo, hi));
        room.door = {d, d + p_.door_cells};
      } else if (o.size() > 0) {
        const int d = o.begin + std::max(0, (o.size() - p_.door_cells) / 2);
        room.door = {d, std::min(o.end, d + p_.door_cells)};
      }
      out_.rooms.push_back(room);
    }
  }

  const CorridorLattice& l_;
  const LayoutParams& p_;
  Rng& rng_;
  BuildingLayout out_;
};

}  // namespace

BuildingLayout LayOutRooms(const CorridorLattice& lattice, const Rect& interior, const LayoutParams& params, Rng& rng) {
  return LayoutBuilder(lattice, interior, params, rng).Build();
}

}  // namespace placegraph::sim
