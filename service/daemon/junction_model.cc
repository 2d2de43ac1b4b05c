#include "service/daemon/junction_model.h"

#include <unistd.h>

#include <system_error>
#include <vector>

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
  if (junction_model == "none") return Classifier();
  // The SVM classifier (service/mapping/junctions/) is not in this build yet: no junction layer.
  return Classifier();
}

}  // namespace placegraph::daemon
