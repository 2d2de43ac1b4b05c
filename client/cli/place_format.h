// How the place commands (places, place, render) show a place: class names, top objects, JSON.
// Shared by those commands so the three agree on every field.
#ifndef PLACEGRAPH_CLIENT_CLI_PLACE_FORMAT_H_
#define PLACEGRAPH_CLIENT_CLI_PLACE_FORMAT_H_

#include <string>

#include "client/cli/json_writer.h"
#include "service/core/queries.h"

namespace placegraph::cli {

// "chair" for 56; "class 99" outside the COCO-80 list.
std::string ObjectClassName(uint16_t class_id);
// The `count` most frequent objects, "chair x3, tv x1".
std::string TopObjects(const core::PlaceInfo& place, size_t count);
// One place as a JSON object (id, category, keyframes, centroid, extent, merged_into, objects,
// neighbours, robots).
void WritePlaceJson(const core::PlaceInfo& place, JsonWriter& json);

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_PLACE_FORMAT_H_
