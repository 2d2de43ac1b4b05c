#include "service/mapping/st360/place_extent_index.h"

#include <algorithm>
#include <set>
#include <utility>
#include <tuple>


namespace placegraph::mapping::st360 {

bool PlaceExtentIndex::Offer(uint64_t place, uint32_t seq, const Eigen::Vector2d& position) {
  const GridCell key = GridCell::Of(position, options_.cell_size_m);
  std::vector<Entry>& cell = cells_.At(key);
  if (cell.size() >= static_cast<size_t>(options_.max_entries_per_cell)) return false;
  const auto mine = std::count_if(cell.begin(), cell.end(), [&](const Entry& e) { return e.place == place; });
  if (mine >= options_.references_per_cell) return false;
  if (mine == 0) cells_of_[place].push_back(key);
  cell.push_back({place, seq, position});
  return true;
}

void PlaceExtentIndex::Relabel(uint64_t source, uint64_t target) {
  auto it = cells_of_.find(source);
  if (it == cells_of_.end()) return;
  const std::vector<GridCell> cells = std::move(it->second);
  cells_of_.erase(it);
  MoveReferences(source, target, cells, [](uint32_t) { return true; });
}

void PlaceExtentIndex::Reassign(uint64_t source, const std::vector<std::pair<uint32_t, Eigen::Vector2d>>& keyframes,
                                uint64_t target) {
  // Only the cells the split-off keyframes stand in: a large source has many more.
  std::vector<GridCell> cells;
  std::set<uint32_t> seqs;
  for (const auto& [seq, position] : keyframes) {
    seqs.insert(seq);
    const GridCell c = GridCell::Of(position, options_.cell_size_m);
    if (std::none_of(cells.begin(), cells.end(), [&](GridCell o) { return o.x == c.x && o.y == c.y; })) cells.push_back(c);
  }
  MoveReferences(source, target, cells, [&](uint32_t seq) { return seqs.count(seq) > 0; });
}

void PlaceExtentIndex::MoveReferences(uint64_t source, uint64_t target, const std::vector<GridCell>& cells,
                                      const std::function<bool(uint32_t)>& moves) {
  std::vector<GridCell>& target_cells = cells_of_[target];
  for (GridCell key : cells) {
    std::vector<Entry>* cell = cells_.Find(key);
    if (cell == nullptr) continue;
    bool target_here = false;
    for (Entry& e : *cell) {
      if (e.place == source && moves(e.seq)) e.place = target;
      if (e.place == target) target_here = true;
    }
    const auto same = [&](GridCell c) { return c.x == key.x && c.y == key.y; };
    if (target_here && std::none_of(target_cells.begin(), target_cells.end(), same)) target_cells.push_back(key);
  }
}

std::vector<Eigen::Vector2d> PlaceExtentIndex::ReferencesOf(uint64_t place, const Eigen::Vector2d& p, double radius,
                                                           const std::function<bool(uint32_t)>& skip) const {
  std::vector<Eigen::Vector2d> result;
  ForEachWithin(p, radius, skip, [&](const Entry& e, double) {
    if (e.place == place) result.push_back(e.position);
  });
  return result;
}

void PlaceExtentIndex::ForEachWithin(const Eigen::Vector2d& p, double radius, const std::function<bool(uint32_t)>& skip,
                                     const std::function<void(const Entry&, double)>& visit) const {
  const GridCell lo = GridCell::Of(p - Eigen::Vector2d(radius, radius), options_.cell_size_m);
  const GridCell hi = GridCell::Of(p + Eigen::Vector2d(radius, radius), options_.cell_size_m);
  cells_.ForEachIn(lo, hi, [&](const std::vector<Entry>& cell) {
    for (const Entry& e : cell) {
      const double d = (e.position - p).norm();
      if (d <= radius && !(skip && skip(e.seq))) visit(e, d);
    }
  });
}

std::vector<PlaceExtentIndex::Candidate> PlaceExtentIndex::Near(const Eigen::Vector2d& p, double radius,
                                                                const std::function<bool(uint32_t)>& skip) const {
  struct Hit {
    uint64_t place;
    double distance;
    uint32_t seq;
  };
  std::vector<Hit> hits;  // a few cells of at most max_entries_per_cell each
  ForEachWithin(p, radius, skip, [&](const Entry& e, double d) { hits.push_back({e.place, d, e.seq}); });
  // By place, then distance, then seq: deterministic whatever the hash order of the cells.
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
    return std::tie(a.place, a.distance, a.seq) < std::tie(b.place, b.distance, b.seq);
  });
  std::vector<Candidate> result;
  for (const Hit& h : hits) {
    if (result.empty() || result.back().place != h.place) result.push_back({h.place, h.distance, {}});
    if (result.back().references.size() < static_cast<size_t>(options_.max_references_per_place)) {
      result.back().references.push_back(h.seq);
    }
  }
  std::stable_sort(result.begin(), result.end(),
                   [](const Candidate& a, const Candidate& b) { return a.distance_m < b.distance_m; });
  if (result.size() > static_cast<size_t>(options_.max_candidate_places)) result.resize(options_.max_candidate_places);
  return result;
}

}  // namespace placegraph::mapping::st360
