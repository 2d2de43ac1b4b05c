// The flags the placegraph-eval commands share (plan files, robots, seeds, ablation, output form)
// and their parse-or-exit step, declared and read in one place. Every command calls them.
#ifndef PLACEGRAPH_CLIENT_EVAL_RUN_FLAGS_H_
#define PLACEGRAPH_CLIENT_EVAL_RUN_FLAGS_H_

#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "service/options/flags.h"
#include "client/eval/place_evaluation.h"
#include "client/eval/plan_split.h"
#include "service/core/status.h"

namespace placegraph::eval {

// --resolution M, and with `with_files` also --floorplan F.png and --gt G.png.
void DefinePlanFlags(options::Flags& flags, bool with_files);
// The plan those flags name (--floorplan required with `with_files`; --gt defaults to the
// benchmark's name beside it). INVALID_ARGUMENT naming the flag.
Result<PlanFiles> ReadPlanFlags(const options::Flags& flags, bool with_files);

// --robots N, --seed S, --repeat K, --ablate.
void DefineRunFlags(options::Flags& flags);
// Copies them into `options` (not the plan).
void ReadRunFlags(const options::Flags& flags, PlaceEvaluationOptions& options);

// --json and --help, which every command has.
void DefineOutputFlags(options::Flags& flags);

// Parses `args`, then runs `read` (which copies the flags into the command's options). With
// --help prints the usage to `out` and returns kExitOk; on a bad flag or a failed `read` prints
// "placegraph-eval <command>: <error>" and the usage to `err` and returns kExitUsage; nullopt when
// the command should go on.
std::optional<int> ParseCommandLine(options::Flags& flags, const std::vector<std::string>& args, std::string_view command,
                                    std::string_view usage, const std::function<Status()>& read, std::ostream& out,
                                    std::ostream& err);

// The benchmark plans: $PLACEGRAPH_SHARED_DIR/data/floorplans, else ../shared/data/floorplans
// from the working folder when it exists, else the source tree's ../shared/data/floorplans.
std::filesystem::path DefaultFloorplansDir();

// --floorplans DIR (default: DefaultFloorplansDir()) and --split FILE (default: DefaultPlanSplit()).
void DefineFolderFlags(options::Flags& flags);
struct PlanFolder {
  std::filesystem::path dir;
  std::vector<PlanFiles> plans;
  PlanSplit split;  // which of them are tuning plans
};
// The plans of --floorplans. With the default folder absent (../shared is not everywhere) it
// prints why and {"skipped": "..."} to `out` and gives exit code kExitOk; a folder given that
// cannot be listed prints "placegraph-eval <command>: <error>" to `err` and gives kExitFailed, a
// --split file that cannot be read or puts a plan in both sets kExitUsage.
std::variant<PlanFolder, int> OpenPlanFolder(const options::Flags& flags, double resolution, std::string_view command,
                                             std::ostream& out, std::ostream& err);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_RUN_FLAGS_H_
