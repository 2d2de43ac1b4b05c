#include "service/daemon/junction_model.h"

#include <unistd.h>

#include <system_error>
#include <vector>

#include "service/core/log.h"
#include "service/mapping/junctions/junction_classifier_factory.h"

namespace placegraph::daemon {
namespace {

constexpr const char* kModelFile = "junction_model.yml.gz";

std::filesystem::path ProgramDirectory() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : exe.parent_path();
}

}  // namespace

Result<std::optional<std::filesystem::path>> ResolveJunctionModel(const std::string& junction_model) {
  if (junction_model == "none") return std::optional<std::filesystem::path>();
  std::vector<std::filesystem::path> candidates;
  if (junction_model == "shipped") {
    if (const std::filesystem::path bin = ProgramDirectory(); !bin.empty()) {
      candidates.push_back(bin.parent_path() / "share" / "placegraph" / kModelFile);
    }
    candidates.push_back(std::filesystem::path(PLACEGRAPH_SOURCE_DIR) / "data" / kModelFile);
  } else {
    candidates.push_back(junction_model);
  }
  std::string looked;
  for (const std::filesystem::path& candidate : candidates) {
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error)) return std::optional(candidate);
    looked += (looked.empty() ? "" : ", ") + candidate.string();
  }
  return NotFound("junction-model " + junction_model + ": no model file at " + looked);
}

Result<std::shared_ptr<const mapping::junctions::JunctionClassifierInterface>> LoadJunctionModel(
    const std::string& junction_model) {
  using Classifier = std::shared_ptr<const mapping::junctions::JunctionClassifierInterface>;
  Result<std::optional<std::filesystem::path>> path = ResolveJunctionModel(junction_model);
  if (!path.ok()) return path.status();
  if (!*path) return Classifier();
  mapping::junctions::JunctionClassifierOptions options;
  options.model_path = (*path)->string();
  auto classifier = mapping::junctions::CreateJunctionClassifier(options);
  if (!classifier.ok()) {
    return InvalidArgument("junction-model " + junction_model + ": cannot load '" + options.model_path +
                           "': " + classifier.status().message());
  }
  PG_LOG(kInfo) << "junction classifier loaded from " << options.model_path;
  return Classifier(std::move(classifier).value());
}

}  // namespace placegraph::daemon
