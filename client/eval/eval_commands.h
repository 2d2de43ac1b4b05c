// The placegraph-eval commands. Each parses its flags, prints what a person reads and, as its
// last line, one JSON object with the figures (only that with --json). main() dispatches.
#ifndef PLACEGRAPH_CLIENT_EVAL_EVAL_COMMANDS_H_
#define PLACEGRAPH_CLIENT_EVAL_EVAL_COMMANDS_H_

#include <ostream>
#include <string>
#include <vector>

#include "client/eval/segmenter_factory.h"

namespace placegraph::eval {

// Exit codes of every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;  // the evaluation could not run (its error on `err`)
inline constexpr int kExitUsage = 2;   // bad flags (the usage on `err`)

// `places --floorplan F.png [--gt F_gt.png] ...`: one plan over K seeds.
int RunPlacesCommand(const std::vector<std::string>& args, const SegmenterFactory& segmenters, std::ostream& out,
                     std::ostream& err);
// `all [--floorplans DIR] ...`: every plan of a folder, a table and the means.
int RunAllCommand(const std::vector<std::string>& args, const SegmenterFactory& segmenters, std::ostream& out,
                  std::ostream& err);
// `fleet [--floorplans DIR] --robots N --against M ...`: every plan mapped by two fleet sizes on
// the same seeds, their RR and redundant nodes per room compared seed by seed.
int RunFleetCommand(const std::vector<std::string>& args, const SegmenterFactory& segmenters, std::ostream& out,
                    std::ostream& err);
// `score --map M --floorplan F.png ...`: scores a map a running placegraphd keeps.
int RunScoreCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
// `junctions --floorplan F.png [--seed S] ...`: the junction classifier on simulated scans of a plan.
int RunJunctionsCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
// `localize --floorplan F.png [--sequences N] ...`: sequences localized on the junction layer a fleet built (issue 20).
int RunLocalizeCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
// `routes --floorplan F.png [--pairs N] ...`: robots on --cost localizable vs --cost length routes, localized after each edge (issue 21).
int RunRoutesCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
// `scans --csv FILE --angle-min-deg A --angle-increment-deg D --range-max R ...`: real scans classified.
int RunScansCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// `import-grid (--floorplan F.png | --floorplans DIR)`: forks imported from a plan's grid vs its true junctions.
// `categories [--floorplan F.png] [--accuracy A]`: filtered place categories vs per-frame maximum likelihood.
int RunCategoriesCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int RunImportGridCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
// `edge-objects --floorplan F.png [--seed S] [--profile P]`: edge objects, our association vs the paper's SVM.
int RunEdgeObjectsCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_EVAL_COMMANDS_H_
