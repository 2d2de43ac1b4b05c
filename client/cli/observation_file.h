// An observation file (`placegraph localize --observation FILE.json`, README "Localize"): the path a
// robot just travelled, as JSON, read into a localize request. The CLI and its tests call it.
#ifndef PLACEGRAPH_CLIENT_CLI_OBSERVATION_FILE_H_
#define PLACEGRAPH_CLIENT_CLI_OBSERVATION_FILE_H_

#include <string>
#include <string_view>

#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::cli {

// Reads `text` (the file's contents) into a request's robot_id, first_node_detected,
// first_junction and steps. Only the form is checked here: not JSON, an unknown key, a missing or
// mistyped field, an unknown junction type or object class is kInvalidArgument naming the field
// ("steps[1].objects[0].class: ..."). Values (an empty path, a negative length) are the daemon's
// to judge, so every client gets the same answer.
Result<core::LocalizeRequest> ParseObservation(std::string_view text);

// The observation file of `request` (classes by COCO name, turns in degrees): ParseObservation
// reads it back as it was, up to float rounding. Tests and tools write observation files with it.
std::string FormatObservation(const core::LocalizeRequest& request);

// ParseObservation of the file at `path`; a file that cannot be read is kInvalidArgument naming it.
Result<core::LocalizeRequest> ReadObservationFile(const std::string& path);

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_OBSERVATION_FILE_H_
