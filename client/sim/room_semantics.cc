#include "client/sim/room_semantics.h"

#include <algorithm>
#include <cmath>

#include "client/sim/category_objects.h"
#include "client/sim/rng.h"
#include "client/sim/wall_distance.h"

namespace placegraph::sim {
namespace {

constexpr uint64_t kCategoryStream = 11;
constexpr uint64_t kObjectStream = 12;
constexpr double kCorridorMinArea = 8.0;  // a narrow closet is storage, not a corridor
constexpr double kLargeRoomArea = 35.0;

struct Choice {
  RoomCategory category;
  double weight;
};

RoomCategory Draw(const std::vector<Choice>& choices, Rng& rng) {
  double total = 0.0;
  for (const Choice& c : choices) total += c.weight;
  double u = rng.Uniform(0.0, total);
  for (const Choice& c : choices) {
    if (u < c.weight) return c.category;
    u -= c.weight;
  }
  return choices.back().category;
}

uint16_t DrawClass(const CategoryObjects& objects, Rng& rng) {
  double total = 0.0;
  for (const WeightedClass& c : objects.classes) total += c.weight;
  double u = rng.Uniform(0.0, total);
  for (const WeightedClass& c : objects.classes) {
    if (u < c.weight) return c.class_id;
    u -= c.weight;
  }
  return objects.classes.back().class_id;
}

RoomCategory Categorize(const Room& room, const RoomShape& shape, const SemanticsOptions& options, Rng& rng) {
  if (room.kind == RoomKind::kCorridor) return RoomCategory::kCorridor;
  const bool thin = shape.mean_width_m <= options.corridor_max_width_m;
  const bool stretched = shape.aspect >= options.corridor_min_aspect;
  if (room.kind == RoomKind::kUnknown && thin && stretched && shape.area_m2 >= kCorridorMinArea) {
    return RoomCategory::kCorridor;
  }
  if (shape.area_m2 >= options.hall_min_area_m2) return RoomCategory::kHall;
  if (shape.area_m2 <= options.small_room_max_area_m2) {
    return Draw({{RoomCategory::kStorage, 0.5}, {RoomCategory::kWashroom, 0.5}}, rng);
  }
  if (shape.area_m2 >= kLargeRoomArea) {
    return Draw({{RoomCategory::kLab, 0.5}, {RoomCategory::kMeetingRoom, 0.3}, {RoomCategory::kKitchen, 0.2}}, rng);
  }
  return Draw({{RoomCategory::kOffice, 0.6},
               {RoomCategory::kMeetingRoom, 0.15},
               {RoomCategory::kKitchen, 0.15},
               {RoomCategory::kLab, 0.05},
               {RoomCategory::kWashroom, 0.05}},
              rng);
}

}  // namespace

Status SemanticsOptions::Validate() const {
  if (!(objects_per_m2 >= 0.0)) return InvalidArgument("objects_per_m2 must be >= 0");
  if (max_objects_per_room < 0) return InvalidArgument("max_objects_per_room must be >= 0");
  if (!(wall_distance_min_m >= 0.0)) return InvalidArgument("wall_distance_min_m must be >= 0");
  if (!(wall_distance_max_m >= wall_distance_min_m)) {
    return InvalidArgument("wall_distance_max_m must be >= wall_distance_min_m");
  }
  if (!(min_object_spacing_m >= 0.0)) return InvalidArgument("min_object_spacing_m must be >= 0");
  if (!(corridor_max_width_m > 0.0)) return InvalidArgument("corridor_max_width_m must be > 0");
  if (!(corridor_min_aspect > 0.0)) return InvalidArgument("corridor_min_aspect must be > 0");
  if (!(hall_min_area_m2 > 0.0)) return InvalidArgument("hall_min_area_m2 must be > 0");
  if (!(small_room_max_area_m2 > 0.0)) return InvalidArgument("small_room_max_area_m2 must be > 0");
  return Status::Ok();
}

std::vector<RoomShape> MeasureRooms(const World& world) {
  const GridGeometry& g = world.labels.geometry();
  const size_t n = world.rooms.size();
  // A room's border: unlabelled cells and cells touching another room.
  std::vector<uint8_t> border(g.num_cells(), 0);
  for (size_t i = 0; i < border.size(); ++i) {
    const uint32_t l = world.labels.labels()[i];
    if (l == 0) {
      border[i] = 1;
      continue;
    }
    for (const CellIndex nb : FourNeighbours(g.CellAt(i))) {
      const uint32_t m = world.labels.LabelAt(nb);
      if (m != 0 && m != l) border[i] = 1;
    }
  }
  const std::vector<float> depth = DistanceToSources(border, g);
  struct Sums {
    double count = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, depth = 0;
  };
  std::vector<Sums> sums(n);
  for (size_t i = 0; i < g.num_cells(); ++i) {
    const uint32_t l = world.labels.labels()[i];
    if (l == 0 || l > n) continue;
    const CellIndex c = g.CellAt(i);
    Sums& s = sums[l - 1];
    s.count += 1;
    s.sx += c.x;
    s.sy += c.y;
    s.sxx += static_cast<double>(c.x) * c.x;
    s.syy += static_cast<double>(c.y) * c.y;
    s.sxy += static_cast<double>(c.x) * c.y;
    // A border cell is half a cell from the border line.
    s.depth += depth[i] + 0.5 * g.resolution;
  }
  std::vector<RoomShape> shapes(n);
  const double r = g.resolution;
  for (size_t i = 0; i < n; ++i) {
    const Sums& s = sums[i];
    RoomShape& shape = shapes[i];
    if (s.count == 0) continue;
    shape.area_m2 = s.count * r * r;
    const double mx = s.sx / s.count, my = s.sy / s.count;
    shape.centroid = g.origin + (Eigen::Vector2d(mx, my) + Eigen::Vector2d(0.5, 0.5)) * r;
    shape.mean_width_m = 4.0 * s.depth / s.count;
    shape.aspect = shape.area_m2 / (shape.mean_width_m * shape.mean_width_m);
    // Principal second moments of the cells (plus a cell's own 1/12 so a line has width).
    const double cxx = s.sxx / s.count - mx * mx + 1.0 / 12.0;
    const double cyy = s.syy / s.count - my * my + 1.0 / 12.0;
    const double cxy = s.sxy / s.count - mx * my;
    const double mean = 0.5 * (cxx + cyy);
    const double spread = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
    shape.elongation = std::sqrt((mean + spread) / std::max(mean - spread, 1e-12));
  }
  return shapes;
}

WorldSemantics MakeWorldSemantics(const World& world, const SemanticsOptions& options, uint64_t seed) {
  assert(options.Validate().ok());
  WorldSemantics out;
  out.shapes = MeasureRooms(world);
  const Rng root(seed);
  for (size_t i = 0; i < world.rooms.size(); ++i) {
    Rng rng = root.Fork(kCategoryStream).Fork(i + 1);
    out.categories.push_back(Categorize(world.rooms[i], out.shapes[i], options, rng));
  }

  // Candidate cells per room: free, inside the room, at the wanted distance from a wall.
  const std::vector<float> wall = WallDistance(world.grid);
  const GridGeometry& g = world.grid.geometry();
  std::vector<std::vector<size_t>> candidates(world.rooms.size());
  for (size_t c = 0; c < g.num_cells(); ++c) {
    const uint32_t l = world.labels.labels()[c];
    if (l == 0 || l > world.rooms.size() || world.grid.cells()[c] != CellState::kFree) continue;
    if (wall[c] >= options.wall_distance_min_m && wall[c] <= options.wall_distance_max_m) candidates[l - 1].push_back(c);
  }
  const double spacing2 = options.min_object_spacing_m * options.min_object_spacing_m;
  for (size_t i = 0; i < world.rooms.size(); ++i) {
    if (candidates[i].empty()) continue;
    Rng rng = root.Fork(kObjectStream).Fork(i + 1);
    const CategoryObjects& table = ObjectsFor(out.categories[i]);
    const double mean = out.shapes[i].area_m2 * options.objects_per_m2 * table.density_scale;
    // floor(mean) plus one more with the fractional chance: the right mean, no libm.
    int count = static_cast<int>(mean) + (rng.Bernoulli(mean - std::floor(mean)) ? 1 : 0);
    count = std::clamp(std::max(count, table.min_objects), 0, options.max_objects_per_room);
    std::vector<Eigen::Vector2d> placed;
    const int attempts = 20 * count;
    for (int a = 0; a < attempts && static_cast<int>(placed.size()) < count; ++a) {
      const size_t cell = candidates[i][static_cast<size_t>(
          rng.UniformInt(0, static_cast<int64_t>(candidates[i].size()) - 1))];
      const Eigen::Vector2d p = g.CellToWorld(g.CellAt(cell));
      const bool crowded = std::any_of(placed.begin(), placed.end(),
                                       [&](const Eigen::Vector2d& q) { return (q - p).squaredNorm() < spacing2; });
      if (crowded) continue;
      placed.push_back(p);
      out.objects.push_back({DrawClass(table, rng), p, static_cast<uint32_t>(i + 1)});
    }
  }
  return out;
}

}  // namespace placegraph::sim
