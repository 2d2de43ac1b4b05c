#include "client/sim/landmarks.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "client/sim/rng.h"

namespace placegraph::sim {
namespace {

constexpr uint64_t kPlacementStream = 1;
constexpr uint64_t kDescriptorStream = 2;

}  // namespace

Status LandmarkOptions::Validate() const {
  if (!(per_metre_of_wall >= 0.0)) return InvalidArgument("per_metre_of_wall must be >= 0");
  return Status::Ok();
}

std::vector<Landmark> PlaceLandmarks(const OccupancyGrid& grid, const LandmarkOptions& options) {
  assert(options.Validate().ok());
  struct Candidate {
    CellIndex cell;
    CellIndex anchor;
  };
  std::vector<Candidate> candidates;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.at({x, y}) == CellState::kFree) continue;
      for (const CellIndex n : FourNeighbours({x, y})) {
        if (grid.IsFree(n)) candidates.push_back({{x, y}, n});
      }
    }
  }
  const double wanted = std::round(options.per_metre_of_wall * static_cast<double>(candidates.size()) * grid.resolution());
  const size_t count = std::min(candidates.size(), static_cast<size_t>(wanted));

  // Partial Fisher-Yates picks `count` candidates; sorting the picks back into row-major
  // order makes ids follow the map, not the draw.
  Rng placement = Rng(options.seed).Fork(kPlacementStream);
  std::vector<size_t> order(candidates.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (size_t i = 0; i < count; ++i) {
    const size_t j = static_cast<size_t>(placement.UniformInt(static_cast<int64_t>(i), static_cast<int64_t>(order.size()) - 1));
    std::swap(order[i], order[j]);
  }
  order.resize(count);
  std::sort(order.begin(), order.end());

  Rng descriptors = Rng(options.seed).Fork(kDescriptorStream);
  std::vector<Landmark> landmarks(count);
  for (size_t k = 0; k < count; ++k) {
    Landmark& l = landmarks[k];
    l.id = k + 1;
    l.cell = candidates[order[k]].cell;
    l.anchor = candidates[order[k]].anchor;
    l.position = grid.CellToWorld(l.cell);
    for (size_t b = 0; b < l.descriptor.size(); b += 8) {
      const uint64_t word = descriptors.NextU64();
      for (size_t i = 0; i < 8; ++i) l.descriptor[b + i] = static_cast<uint8_t>(word >> (8 * i));
    }
  }
  return landmarks;
}

}  // namespace placegraph::sim
