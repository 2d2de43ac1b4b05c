// The map's layers drawn into a PNG over a floor plan (or a plain canvas around the keyframes):
// `placegraph render` and `placegraph export --format png` share the flags and the drawing.
#ifndef PLACEGRAPH_CLIENT_CLI_MAP_PNG_H_
#define PLACEGRAPH_CLIENT_CLI_MAP_PNG_H_

#include <string>

#include "client/render/live_layer.h"
#include "service/core/status.h"
#include "service/options/flags.h"

namespace placegraph::cli {

// --floorplan, --resolution, --scale.
void DefineMapPngFlags(options::Flags* flags);
// The floor plan exists and the resolution is a number > 0; `png` names a .png file in an
// existing folder. A non-OK status names the flag.
Status CheckMapPngFlags(const options::Flags& flags, const std::string& png, const std::string& png_flag);
// Draws `layers` of map `map_id` into `png` (client/render), titled with its counts.
Status WriteMapPng(const render::MapLayers& layers, const std::string& map_id, const options::Flags& flags,
                   const std::string& png);

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_MAP_PNG_H_
