// How the place commands (places, place, render) show a place: class names, top objects, JSON.
// Shared by those commands so the three agree on every field.
#ifndef PLACEGRAPH_CLIENT_CLI_PLACE_FORMAT_H_
#define PLACEGRAPH_CLIENT_CLI_PLACE_FORMAT_H_

#include <string>
#include <vector>

#include "client/cli/json_writer.h"
#include "service/core/queries.h"

namespace placegraph::cli {

// "chair" for 56; "class 99" outside the COCO-80 list.
std::string ObjectClassName(uint16_t class_id);
// The `count` most frequent objects seen from at least kMinSightings of the place's keyframes,
// "chair x3, tv x1"; "-" for none. A class one keyframe saw may be a false detection or a glimpse
// through a door; `placegraph place` lists it. Sightings 0 (a row older than the count) is kept.
inline constexpr uint32_t kMinSightings = 2;
std::string TopObjects(const core::PlaceInfo& place, size_t count);
// "3, 7, 9", then " and N more" when the daemon counted `total` but listed fewer; "-" for none.
std::string ListWithRest(const std::vector<std::string>& listed, uint32_t total);
// How many neighbours / robots a place has: the daemon's count; 0 when the reply was not made by
// the daemon's handler (a test's, a store's), then those listed.
size_t NeighbourCount(const core::PlaceInfo& place);
size_t RobotCount(const core::PlaceInfo& place);
// One place as a JSON object (id, category, keyframes, centroid, extent, merged_into, objects,
// neighbours, robots: the listed ones, neighbour_count, robot_count: all).
void WritePlaceJson(const core::PlaceInfo& place, JsonWriter& json);
// "office (filtered from 37 classifier vectors, P 0.93)" for a category robots' vectors gave,
// "kitchen" for one guessed from objects and shape, "-" for none.
std::string CategoryText(const core::PlaceInfo& place);

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_PLACE_FORMAT_H_
