// Which benchmark plans rules and constants may be chosen on (tuning) and which are only reported
// (validation). `all` and `fleet` report both sets apart; a plan named in neither counts as validation.
#ifndef PLACEGRAPH_CLIENT_EVAL_PLAN_SPLIT_H_
#define PLACEGRAPH_CLIENT_EVAL_PLAN_SPLIT_H_

#include <filesystem>
#include <set>
#include <string>
#include <string_view>

#include "service/core/status.h"

namespace placegraph::eval {

enum class PlanSet { kTuning, kValidation };

std::string_view PlanSetName(PlanSet set);  // "tuning", "validation"

struct PlanSplit {
  std::set<std::string> tuning;      // plan names (file stems) a rule or constant may be fitted on
  std::set<std::string> validation;  // plan names only reported; unnamed plans are validation too

  // Names the broken rule: no plan in both sets, no empty name.
  Status Validate() const;
  // kTuning for a plan in `tuning`, kValidation for every other plan (plans never seen included).
  PlanSet SetOf(const std::string& plan) const;
};

// The split DEPARTURES.md "Tuning and validation plans" gives: 8 tuning plans, 5 validation plans,
// each set mixing labs, offices and SLAM-style maps.
PlanSplit DefaultPlanSplit();

// A split file: one "tuning NAME" or "validation NAME" a line; blank lines and "#" comments are
// skipped. INVALID_ARGUMENT naming the line for anything else or for a plan in both sets;
// NOT_FOUND when the file cannot be read.
Result<PlanSplit> ReadPlanSplit(const std::filesystem::path& file);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_PLAN_SPLIT_H_
