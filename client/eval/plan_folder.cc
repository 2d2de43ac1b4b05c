#include "client/eval/plan_folder.h"

#include <algorithm>
#include <string>

#include "client/sim/world.h"

namespace placegraph::eval {
namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Result<std::vector<PlanFiles>> ListPlans(const std::filesystem::path& dir, double resolution) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return NotFound("'" + dir.string() + "' is not a folder");
  std::vector<PlanFiles> plans;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::filesystem::path& path = entry.path();
    const std::string stem = path.stem().string();
    if (path.extension() != ".png" || EndsWith(stem, "_gt_segmentation") || EndsWith(stem, "_furnitures")) continue;
    const std::filesystem::path gt = sim::GroundTruthPathFor(path);
    if (!std::filesystem::exists(gt)) continue;
    plans.push_back({path, gt, resolution});
  }
  if (ec) return Unavailable("cannot list '" + dir.string() + "': " + ec.message());
  std::sort(plans.begin(), plans.end(),
            [](const PlanFiles& a, const PlanFiles& b) { return a.floorplan.filename() < b.floorplan.filename(); });
  return plans;
}

}  // namespace placegraph::eval
