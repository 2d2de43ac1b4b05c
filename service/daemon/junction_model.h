// The laser junction classifier placegraphd runs, from its `junction-model` option: where the
// model file is and loading it. main() calls LoadJunctionModel once at start.
#ifndef PLACEGRAPH_SERVICE_DAEMON_JUNCTION_MODEL_H_
#define PLACEGRAPH_SERVICE_DAEMON_JUNCTION_MODEL_H_

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "service/core/status.h"
#include "service/mapping/junctions/junction_classifier_interface.h"

namespace placegraph::daemon {

// The file `junction_model` names: nullopt for "none"; for "shipped" the installed copy beside the
// program (<bin>/../share/placegraph/junction_model.yml.gz) when there is one, else the source
// tree's data/junction_model.yml.gz (a placegraphd run from its build tree); any other value is the
// file itself. Errors: kNotFound naming every place looked in when the file does not exist.
Result<std::optional<std::filesystem::path>> ResolveJunctionModel(const std::string& junction_model);

// The classifier of `junction_model`, loaded (null for "none": no junction layer). Errors: the
// resolution's, or kInvalidArgument naming the file when it does not load: placegraphd refuses to
// start rather than run without the junction layer it was told to run.
Result<std::shared_ptr<const mapping::junctions::JunctionClassifierInterface>> LoadJunctionModel(
    const std::string& junction_model);

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_JUNCTION_MODEL_H_
