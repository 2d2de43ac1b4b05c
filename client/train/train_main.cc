// placegraph-train-junctions: generates labelled scans from seeded generated buildings, picks
// C and γ by 5-fold cross-validation and writes the junction SVM (data/junction_model.yml.gz).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "client/sim/world.h"
#include "client/train/junction_training.h"
#include "client/train/scan_classification.h"

namespace placegraph::train {
namespace {

constexpr char kUsage[] =
    "usage: placegraph-train-junctions [--out FILE] [--seed S] [--buildings N] [--scans-per-class N]\n"
    "                                  [--door-closed-probability P] [--bins N_b] [--binary]\n"
    "                                  [--no-cross-validation] [--plans DIR | --no-plans]\n"
    "                                  [--plan-scans-per-class N] [--plan-none-scans N] [--c C --gamma G]\n"
    "                                  [--path-junction-scans N] [--path-none-scans N]\n"
    "  --out FILE             model file (default data/junction_model.yml.gz; .gz compresses)\n"
    "  --seed S               buildings, poses and noise (default 1)\n"
    "  --buildings N          generated buildings (default 12)\n"
    "  --scans-per-class N    scans of each of NONE, END, T, L, CROSS (default 300)\n"
    "  --door-closed-probability P  per room: its doors closed (default 0.3)\n"
    "  --bins N_b             signature bins (default 50)\n"
    "  --binary               binary features (free beyond 4 m) instead of analog\n"
    "  --no-cross-validation  train with the paper's C = 5, gamma = 1\n"
    "  --plans DIR            folder holding the tuning plans (default: $PLACEGRAPH_SHARED_DIR/data/floorplans,\n"
    "                         else ../shared/data/floorplans); their simulated scans join the generated ones\n"
    "  --no-plans             generated buildings only\n"
    "  --c C, --gamma G       train with these (no cross-validation)\n"
    "  --plan-scans-per-class N  scans of each junction class drawn per tuning plan (default 100)\n"
    "  --plan-none-scans N    NONE scans drawn per tuning plan (default 600)\n"
    "  --path-junction-scans N  scans typed END/T/L/CROSS along a simulated fleet's tours per plan (default 0)\n"
    "  --path-none-scans N    NONE scans along those tours (rooms, doors, corridor) per plan (default 0)\n";

constexpr uint64_t kHeldOutSeedOffset = 1000;

std::filesystem::path DefaultPlansDir() {
  if (const char* shared = std::getenv("PLACEGRAPH_SHARED_DIR"); shared != nullptr && *shared != '\0') {
    return std::filesystem::path(shared) / "data" / "floorplans";
  }
  const std::filesystem::path beside = std::filesystem::path("..") / "shared" / "data" / "floorplans";
  if (std::filesystem::is_directory(beside)) return beside;
  return std::filesystem::path(PLACEGRAPH_TRAIN_SOURCE_DIR) / ".." / "shared" / "data" / "floorplans";
}

// The tuning plans found in `dir` (TuningPlanNames order); the names of those missing in `missing`.
std::vector<std::filesystem::path> TuningPlansIn(const std::filesystem::path& dir, std::vector<std::string>& missing) {
  std::vector<std::filesystem::path> found;
  for (const std::string& name : TuningPlanNames()) {
    const std::filesystem::path png = dir / (name + ".png");
    if (std::filesystem::is_regular_file(png) && std::filesystem::is_regular_file(sim::GroundTruthPathFor(png))) {
      found.push_back(png);
    } else {
      missing.push_back(name);
    }
  }
  return found;
}

int Run(const std::vector<std::string>& args) {
  JunctionTrainingOptions options;
  std::filesystem::path out = "data/junction_model.yml.gz";
  std::filesystem::path plans_dir = DefaultPlansDir();
  bool use_plans = true;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--binary") {
      options.signature.feature = mapping::junctions::SignatureFeature::kBinary;
    } else if (a == "--no-plans") {
      use_plans = false;
    } else if (has_value && a == "--plans") {
      plans_dir = args[++i];
    } else if (has_value && a == "--c") {
      options.parameters.c = std::stod(args[++i]);
      options.cross_validate = false;
    } else if (has_value && a == "--gamma") {
      options.parameters.gamma = std::stod(args[++i]);
      options.cross_validate = false;
    } else if (has_value && a == "--plan-none-scans") {
      options.plan_none_scans = std::stoi(args[++i]);
    } else if (has_value && a == "--path-junction-scans") {
      options.path_junction_scans = std::stoi(args[++i]);
    } else if (has_value && a == "--path-none-scans") {
      options.path_none_scans = std::stoi(args[++i]);
    } else if (has_value && a == "--plan-scans-per-class") {
      options.plan_scans_per_class = std::stoi(args[++i]);
    } else if (a == "--no-cross-validation") {
      options.cross_validate = false;
    } else if (has_value && a == "--out") {
      out = args[++i];
    } else if (has_value && a == "--seed") {
      options.scans.seed = std::stoull(args[++i]);
    } else if (has_value && a == "--buildings") {
      options.scans.buildings = std::stoi(args[++i]);
    } else if (has_value && a == "--scans-per-class") {
      options.scans.scans_per_class = std::stoi(args[++i]);
    } else if (has_value && a == "--door-closed-probability") {
      options.scans.door_closed_probability = std::stod(args[++i]);
    } else if (has_value && a == "--bins") {
      options.signature.num_bins = std::stoi(args[++i]);
    } else {
      std::cerr << "placegraph-train-junctions: bad flag '" << a << "'\n" << kUsage;
      return 2;
    }
  }
  if (use_plans) {
    std::vector<std::string> missing;
    options.plans = TuningPlansIn(plans_dir, missing);
    if (!missing.empty()) {
      std::cerr << "placegraph-train-junctions: warning: " << missing.size() << " of " << TuningPlanNames().size()
                << " tuning plans not in " << plans_dir.string() << " (first: " << missing.front()
                << "): trained without them, the model differs from the shipped one\n";
    }
    std::cout << "tuning plans: " << options.plans.size() << " from " << plans_dir.string() << "\n";
  }
  if (Status s = options.Validate(); !s.ok()) {
    std::cerr << "placegraph-train-junctions: " << s.message() << "\n";
    return 2;
  }
  Result<TrainedJunctionModel> model = TrainJunctionModel(options);
  if (!model.ok()) {
    std::cerr << "placegraph-train-junctions: " << model.status().ToString() << "\n";
    return 1;
  }
  std::cout << "training scans per class:";
  for (const core::JunctionType t : kAllJunctionClasses) {
    std::cout << " " << JunctionClassName(t) << " " << model->class_counts[static_cast<size_t>(t)];
  }
  std::cout << " (" << model->skipped << " without a signature)\n";
  if (model->selection) {
    std::cout << options.selection.folds << "-fold cross-validation accuracy:\n";
    for (const auto& p : model->selection->grid) {
      std::cout << "  C " << std::setw(5) << p.parameters.c << "  gamma " << std::setw(5) << p.parameters.gamma << "  "
                << std::fixed << std::setprecision(4) << p.accuracy << std::defaultfloat << "\n";
    }
  }
  const auto& parameters = model->classifier->parameters();
  std::cout << "trained: C " << parameters.c << ", gamma " << parameters.gamma << ", "
            << model->classifier->support_vector_count() << " support vectors\n";
  if (Status s = model->classifier->Save(out); !s.ok()) {
    std::cerr << "placegraph-train-junctions: " << s.ToString() << "\n";
    return 1;
  }
  std::cout << "wrote " << out.string() << " (" << std::filesystem::file_size(out) << " bytes)\n";

  // Buildings the model never saw (another seed): what it does on generated plans.
  sim::JunctionScanSetOptions held_out = options.scans;
  held_out.seed = options.scans.seed + kHeldOutSeedOffset;
  held_out.buildings = std::max(2, options.scans.buildings / 2);
  held_out.scans_per_class = std::max(10, options.scans.scans_per_class / 2);
  Result<std::vector<sim::LabelledScan>> scans = sim::GenerateJunctionScanSet(held_out);
  if (!scans.ok()) {
    std::cerr << "placegraph-train-junctions: " << scans.status().ToString() << "\n";
    return 1;
  }
  const ScanClassification result = ClassifyLabelledScans(*model->classifier, *scans);
  std::cout << "held-out buildings (seed " << held_out.seed << "): accuracy " << result.confusion.Accuracy()
            << ", without NONE " << result.confusion.AccuracyWithoutNone() << "\n";
  result.confusion.PrintTable(std::cout);
  for (const auto& [scanner, confusion] : result.by_scanner) {
    std::cout << "  " << scanner << ": accuracy " << confusion.Accuracy() << ", without NONE "
              << confusion.AccuracyWithoutNone() << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace placegraph::train

int main(int argc, char** argv) {
  try {
    return placegraph::train::Run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::exception& e) {  // std::stoi on a bad number
    std::cerr << "placegraph-train-junctions: bad number: " << e.what() << "\n";
    return 2;
  }
}
