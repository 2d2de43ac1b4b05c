#include "client/eval/plan_split.h"

#include <fstream>
#include <sstream>

namespace placegraph::eval {

std::string_view PlanSetName(PlanSet set) { return set == PlanSet::kTuning ? "tuning" : "validation"; }

Status PlanSplit::Validate() const {
  for (const std::string& plan : tuning) {
    if (plan.empty()) return InvalidArgument("a plan name is empty");
    if (validation.count(plan) != 0) {
      return InvalidArgument("plan '" + plan + "' is in both the tuning and the validation set");
    }
  }
  for (const std::string& plan : validation) {
    if (plan.empty()) return InvalidArgument("a plan name is empty");
  }
  return Status::Ok();
}

PlanSet PlanSplit::SetOf(const std::string& plan) const {
  return tuning.count(plan) != 0 ? PlanSet::kTuning : PlanSet::kValidation;
}

PlanSplit DefaultPlanSplit() {
  return {.tuning = {"Freiburg52_scan", "NLB", "lab_b_scan", "lab_c_scan", "lab_ipa", "office_a", "office_d",
                     "office_h"},
          .validation = {"Freiburg79_scan", "lab_d_scan", "lab_intel", "office_c", "office_f"}};
}

Result<PlanSplit> ReadPlanSplit(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return NotFound("cannot read the split file " + file.string());
  PlanSplit split;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line.substr(0, line.find('#')));
    std::string set, plan, extra;
    if (!(words >> set)) continue;
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    if (!(words >> plan) || (words >> extra) || (set != "tuning" && set != "validation")) {
      return InvalidArgument(where + "want 'tuning NAME' or 'validation NAME', got '" + line + "'");
    }
    (set == "tuning" ? split.tuning : split.validation).insert(plan);
    if (Status s = split.Validate(); !s.ok()) return InvalidArgument(where + s.message());
  }
  return split;
}

}  // namespace placegraph::eval
