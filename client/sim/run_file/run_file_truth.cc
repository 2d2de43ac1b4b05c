#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "client/sim/run_file/run_file_codec.h"

namespace placegraph::sim::run_file {
namespace {

constexpr uint32_t kMaxJunctionType = static_cast<uint32_t>(core::JunctionType::kCross);
constexpr uint32_t kMaxCellState = static_cast<uint32_t>(sim::CellState::kUnknown);
// The largest raster a run file may claim (16384 x 16384 cells: 800 m square at 5 cm), so a
// damaged width or height is refused instead of allocated.
constexpr uint64_t kMaxRasterCells = uint64_t{1} << 28;

void GeometryToProto(const sim::GridGeometry& g, proto::Raster* out) {
  out->set_width(g.width);
  out->set_height(g.height);
  out->set_resolution(g.resolution);
  out->set_origin_x(g.origin.x());
  out->set_origin_y(g.origin.y());
}

template <typename T>
void RunLengths(const std::vector<T>& values, proto::Raster* out) {
  for (size_t i = 0; i < values.size();) {
    size_t j = i;
    while (j < values.size() && values[j] == values[i]) ++j;
    out->add_run_values(static_cast<uint32_t>(values[i]));
    out->add_run_lengths(static_cast<uint32_t>(j - i));
    i = j;
  }
}

// The raster's geometry and its decoded values; INVALID_ARGUMENT when the geometry is no grid's
// (a resolution that is not finite and > 0, an origin that is not finite, more than
// kMaxRasterCells cells) or the runs do not fill it. Checked before anything is allocated.
Result<std::vector<uint32_t>> Decode(const proto::Raster& in, const std::string& what, sim::GridGeometry* geometry) {
  if (in.width() < 0 || in.height() < 0 || in.run_values_size() != in.run_lengths_size()) {
    return InvalidArgument(what + " raster is malformed");
  }
  // A grid divides by its resolution (placegraph-fuzz-run-file: a run file without a grid
  // stopped the reader on OccupancyGrid's assert).
  if (!(std::isfinite(in.resolution()) && in.resolution() > 0.0) || !std::isfinite(in.origin_x()) ||
      !std::isfinite(in.origin_y())) {
    return InvalidArgument(what + " raster needs a finite resolution > 0 and a finite origin");
  }
  geometry->width = in.width();
  geometry->height = in.height();
  geometry->resolution = in.resolution();
  geometry->origin = Eigen::Vector2d(in.origin_x(), in.origin_y());
  if (geometry->num_cells() > kMaxRasterCells) {
    return InvalidArgument(what + " raster of " + std::to_string(geometry->num_cells()) + " cells, more than " +
                           std::to_string(kMaxRasterCells));
  }
  uint64_t total = 0;
  for (const uint32_t n : in.run_lengths()) total += n;
  if (total != geometry->num_cells()) {
    return InvalidArgument(what + " raster runs cover " + std::to_string(total) + " cells, not " +
                           std::to_string(geometry->num_cells()));
  }
  std::vector<uint32_t> values;
  values.reserve(geometry->num_cells());
  for (int i = 0; i < in.run_values_size(); ++i) values.insert(values.end(), in.run_lengths(i), in.run_values(i));
  return values;
}

Result<core::JunctionType> JunctionFromProto(proto::JunctionType type) {
  const auto value = static_cast<uint32_t>(type);
  if (value > kMaxJunctionType) return InvalidArgument("unknown junction type " + std::to_string(value));
  return static_cast<core::JunctionType>(value);
}

}  // namespace

void ToProto(const sim::KeyframeTruth& in, proto::KeyframeTruth* out) {
  out->set_keyframe_id(in.keyframe_id);
  ToProto(in.true_pose, out->mutable_true_pose());
  out->set_room_label(in.room_label);
  out->set_junction(static_cast<proto::JunctionType>(in.junction));
  out->mutable_detection_object_ids()->Add(in.detection_object_ids.begin(), in.detection_object_ids.end());
}

Result<sim::KeyframeTruth> FromProto(const proto::KeyframeTruth& in) {
  sim::KeyframeTruth out;
  out.keyframe_id = in.keyframe_id();
  out.true_pose = FromProto(in.true_pose());
  out.room_label = in.room_label();
  Result<core::JunctionType> junction = JunctionFromProto(in.junction());
  if (!junction.ok()) return junction.status();
  out.junction = *junction;
  out.detection_object_ids.assign(in.detection_object_ids().begin(), in.detection_object_ids().end());
  return out;
}

void ToProto(const sim::GroundTruth& in, proto::GroundTruth* out) {
  for (const sim::RoomTruth& r : in.rooms) {
    proto::Room* p = out->add_rooms();
    p->set_label(r.label);
    p->set_name(r.name);
    p->set_category(static_cast<proto::RoomCategory>(r.category));
    p->set_area_m2(r.area_m2);
    p->set_centroid_x(r.centroid.x());
    p->set_centroid_y(r.centroid.y());
  }
  for (const sim::ObjectTruth& o : in.objects) {
    proto::Object* p = out->add_objects();
    p->set_object_id(o.object_id);
    p->set_class_id(o.class_id);
    p->set_x(o.position.x());
    p->set_y(o.position.y());
    p->set_room_label(o.room_label);
  }
  for (const sim::GeneratedJunction& j : in.junctions) {
    proto::Junction* p = out->add_junctions();
    p->set_type(static_cast<proto::JunctionType>(j.type));
    p->set_x(j.position.x());
    p->set_y(j.position.y());
  }
  out->mutable_unreachable_rooms()->Add(in.unreachable_rooms.begin(), in.unreachable_rooms.end());
  GeometryToProto(in.grid.geometry(), out->mutable_grid());
  RunLengths(in.grid.cells(), out->mutable_grid());
  GeometryToProto(in.labels.geometry(), out->mutable_labels());
  RunLengths(in.labels.labels(), out->mutable_labels());
}

Result<sim::GroundTruth> FromProto(const proto::GroundTruth& in) {
  sim::GroundTruth out;
  for (const proto::Room& p : in.rooms()) {
    const auto category = static_cast<uint32_t>(p.category());
    if (category >= static_cast<uint32_t>(sim::kNumRoomCategories)) {
      return InvalidArgument("room " + std::to_string(p.label()) + ": unknown category " + std::to_string(category));
    }
    out.rooms.push_back({p.label(), p.name(), static_cast<sim::RoomCategory>(category), p.area_m2(),
                         Eigen::Vector2d(p.centroid_x(), p.centroid_y())});
  }
  for (const proto::Object& p : in.objects()) {
    if (p.class_id() > UINT16_MAX) return InvalidArgument("object " + std::to_string(p.object_id()) + ": bad class id");
    out.objects.push_back({p.object_id(), static_cast<uint16_t>(p.class_id()), Eigen::Vector2d(p.x(), p.y()),
                           p.room_label()});
  }
  for (const proto::Junction& p : in.junctions()) {
    Result<core::JunctionType> type = JunctionFromProto(p.type());
    if (!type.ok()) return type.status();
    out.junctions.push_back({*type, Eigen::Vector2d(p.x(), p.y())});
  }
  out.unreachable_rooms.assign(in.unreachable_rooms().begin(), in.unreachable_rooms().end());

  sim::GridGeometry grid_geometry;
  Result<std::vector<uint32_t>> cells = Decode(in.grid(), "grid", &grid_geometry);
  if (!cells.ok()) return cells.status();
  out.grid = sim::OccupancyGrid(grid_geometry, sim::CellState::kUnknown);
  for (size_t i = 0; i < cells->size(); ++i) {
    if ((*cells)[i] > kMaxCellState) return InvalidArgument("grid raster holds cell value " + std::to_string((*cells)[i]));
    out.grid.mutable_cells()[i] = static_cast<sim::CellState>((*cells)[i]);
  }
  sim::GridGeometry label_geometry;
  Result<std::vector<uint32_t>> labels = Decode(in.labels(), "labels", &label_geometry);
  if (!labels.ok()) return labels.status();
  out.labels = sim::RoomLabelImage(label_geometry);
  out.labels.mutable_labels() = std::move(labels).value();
  return out;
}

}  // namespace placegraph::sim::run_file
