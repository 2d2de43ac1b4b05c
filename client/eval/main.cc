// placegraph-eval: evaluates place segmentation (`places` one floor plan, `all` every plan of a
// folder, `fleet` two fleet sizes, `score` a map a running placegraphd keeps) and the junction
// classifier (`junctions` on a plan's simulated scans, `scans` on scans from a CSV file).
// main only binds the segmenter and dispatches.
#include <iostream>
#include <string>
#include <vector>

#include "client/eval/default_segmenter.h"
#include "client/eval/eval_commands.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] =
    "usage: placegraph-eval COMMAND [flags]   (COMMAND --help for its flags)\n"
    "  places  one floor plan: simulate, map, score (Table I of 360ST-Mapping)\n"
    "  all     every floor plan of a folder, a table and the means\n"
    "  fleet   every floor plan mapped by N robots and by M on the same seeds: RR compared\n"
    "  score   a map a running placegraphd keeps, against a floor plan's rooms\n"
    "  junctions  the junction classifier on simulated scans of a floor plan (confusion matrix)\n"
    "  localize  sequences localized on the junction layer a fleet built through placegraphd (top-1, top-3)\n"
    "  routes  --cost localizable vs --cost length routes: how often a robot driving them is localized\n"
    "  categories  place categories: Bayesian filter vs per-frame maximum likelihood (simulated classifier)\n"
    "  import-grid  forks imported from a floor plan's grid vs its true junctions\n"
    "  edge-objects  edge objects from detections: our association vs the paper's r1..r8 SVM\n"
    "  scans   scans from a CSV file (one a row) classified with the shipped junction model\n"
    "The last line printed is one JSON object with the figures.\n";

int Run(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    (args.empty() ? std::cerr : std::cout) << kUsage;
    return args.empty() ? kExitUsage : kExitOk;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "places") return RunPlacesCommand(rest, CreateDefaultSegmenter, std::cout, std::cerr);
  if (args[0] == "all") return RunAllCommand(rest, CreateDefaultSegmenter, std::cout, std::cerr);
  if (args[0] == "fleet") return RunFleetCommand(rest, CreateDefaultSegmenter, std::cout, std::cerr);
  if (args[0] == "score") return RunScoreCommand(rest, std::cout, std::cerr);
  if (args[0] == "junctions") return RunJunctionsCommand(rest, std::cout, std::cerr);
  if (args[0] == "localize") return RunLocalizeCommand(rest, std::cout, std::cerr);
  if (args[0] == "routes") return RunRoutesCommand(rest, std::cout, std::cerr);
  if (args[0] == "categories") return RunCategoriesCommand(rest, std::cout, std::cerr);
  if (args[0] == "import-grid") return RunImportGridCommand(rest, std::cout, std::cerr);
  if (args[0] == "edge-objects") return RunEdgeObjectsCommand(rest, std::cout, std::cerr);
  if (args[0] == "scans") return RunScansCommand(rest, std::cout, std::cerr);
  std::cerr << "placegraph-eval: unknown command '" << args[0] << "'\n\n" << kUsage;
  return kExitUsage;
}

}  // namespace
}  // namespace placegraph::eval

int main(int argc, char** argv) { return placegraph::eval::Run(std::vector<std::string>(argv + 1, argv + argc)); }
