// Finds the benchmark floor plans in a folder (../shared/data/floorplans layout).
// `placegraph-eval all` and the end-to-end tests call it.
#ifndef PLACEGRAPH_CLIENT_EVAL_PLAN_FOLDER_H_
#define PLACEGRAPH_CLIENT_EVAL_PLAN_FOLDER_H_

#include <filesystem>
#include <vector>

#include "client/eval/eval_run.h"
#include "service/core/status.h"

namespace placegraph::eval {

// Every "<name>.png" with a "<name>_gt_segmentation.png" beside it, by name; the ground-truth
// images and the "_furnitures" variants are not plans of their own. kNotFound when `dir` is not
// a folder.
Result<std::vector<PlanFiles>> ListPlans(const std::filesystem::path& dir, double resolution);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_PLAN_FOLDER_H_
