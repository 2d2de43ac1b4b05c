#include "client/cli/place_format.h"

#include <algorithm>

#include "client/cli/cell_format.h"
#include "client/sim/coco_classes.h"

namespace placegraph::cli {

std::string ObjectClassName(uint16_t class_id) {
  if (class_id < sim::kCocoClassNames.size()) return std::string(sim::kCocoClassNames[class_id]);
  return "class " + std::to_string(class_id);
}

std::string TopObjects(const core::PlaceInfo& place, size_t count) {
  std::string text;
  size_t listed = 0;
  for (const core::ObjectCount& object : place.objects) {
    if (listed == count) break;
    if (object.sightings != 0 && object.sightings < kMinSightings) continue;
    if (!text.empty()) text += ", ";
    text += ObjectClassName(object.class_id) + " x" + std::to_string(object.count);
    ++listed;
  }
  return text.empty() ? "-" : text;
}

void WritePlaceJson(const core::PlaceInfo& place, JsonWriter& json) {
  json.BeginObject()
      .Field("place_id", place.place_id)
      .Field("category", place.category)
      .Field("keyframes", static_cast<uint64_t>(place.keyframes))
      .Field("centroid_x", place.centroid_x)
      .Field("centroid_y", place.centroid_y)
      .Field("min_x", place.min_x)
      .Field("min_y", place.min_y)
      .Field("max_x", place.max_x)
      .Field("max_y", place.max_y)
      .Field("merged_into", place.merged_into_id)
      .Key("objects")
      .BeginArray();
  for (const core::ObjectCount& object : place.objects) {
    json.BeginObject()
        .Field("class_id", static_cast<uint64_t>(object.class_id))
        .Field("name", ObjectClassName(object.class_id))
        .Field("count", static_cast<uint64_t>(object.count))
        .Field("sightings", static_cast<uint64_t>(object.sightings))
        .EndObject();
  }
  json.EndArray().Key("neighbours").BeginArray();
  for (uint64_t n : place.neighbours) json.Uint(n);
  json.EndArray().Key("robots").BeginArray();
  for (const std::string& r : place.robots) json.String(r);
  json.EndArray()
      .Field("neighbour_count", static_cast<uint64_t>(NeighbourCount(place)))
      .Field("robot_count", static_cast<uint64_t>(RobotCount(place)))
      .Field("category_vectors", static_cast<uint64_t>(place.category_vectors))
      .Field("category_probability", static_cast<double>(place.category_probability))
      .EndObject();
}

std::string CategoryText(const core::PlaceInfo& place) {
  if (place.category.empty()) return "-";
  if (place.category_vectors == 0) return place.category;
  return place.category + " (filtered from " + std::to_string(place.category_vectors) + " classifier vectors, P " +
         FormatFixed(place.category_probability, 2) + ")";
}

std::string ListWithRest(const std::vector<std::string>& listed, uint32_t total) {
  if (listed.empty() && total == 0) return "-";
  std::string out;
  for (const std::string& item : listed) out += (out.empty() ? "" : ", ") + item;
  if (total > listed.size()) {
    out += (out.empty() ? "" : " and ") + std::to_string(total - listed.size()) + " more";
  }
  return out;
}

size_t NeighbourCount(const core::PlaceInfo& place) {
  return std::max<size_t>(place.neighbour_count, place.neighbours.size());
}

size_t RobotCount(const core::PlaceInfo& place) { return std::max<size_t>(place.robot_count, place.robots.size()); }

}  // namespace placegraph::cli
