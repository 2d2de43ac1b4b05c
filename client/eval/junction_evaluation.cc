#include "client/eval/junction_evaluation.h"

#include <memory>

#include "client/sim/junction_pose_sampler.h"
#include "client/sim/laser_scanner.h"
#include "client/sim/room_semantics.h"
#include "client/train/scan_classification.h"
#include "service/mapping/junctions/junction_classifier_factory.h"

namespace placegraph::eval {

std::filesystem::path DefaultJunctionModelPath() {
  return std::filesystem::path(PLACEGRAPH_EVAL_SOURCE_DIR) / mapping::junctions::kShippedJunctionModel;
}

Status JunctionEvaluationOptions::Validate() const {
  if (scans < 1) return InvalidArgument("junctions: scans must be >= 1");
  if (auto m = ScannerModelsNamed(scanner); !m.ok()) return m.status();
  for (const Status& s : {poses.Validate(), clutter.Validate(), truth.Validate()}) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Result<std::vector<sim::ScannerModel>> ScannerModelsNamed(const std::string& name) {
  std::vector<sim::ScannerModel> all = sim::StandardScannerModels();
  if (name == "all") return all;
  for (const sim::ScannerModel& m : all) {
    if (m.name == name) return std::vector<sim::ScannerModel>{m};
  }
  return InvalidArgument("unknown scanner '" + name + "' (sick-180, urg-270, lidar-360 or all)");
}

Result<std::vector<sim::LabelledScan>> SimulatePlanJunctionScans(const sim::World& world,
                                                                 const JunctionEvaluationOptions& options,
                                                                 const std::vector<sim::ScannerModel>& scanners) {
  const sim::WorldSemantics semantics = sim::MakeWorldSemantics(world, sim::SemanticsOptions{}, options.seed);
  std::vector<uint32_t> corridors;
  for (size_t i = 0; i < semantics.categories.size(); ++i) {
    if (semantics.categories[i] == sim::RoomCategory::kCorridor) corridors.push_back(static_cast<uint32_t>(i + 1));
  }
  std::vector<uint8_t> is_corridor(world.labels.max_label() + 1, 0);
  for (const uint32_t l : corridors) is_corridor[l] = 1;
  std::vector<Eigen::Vector2d> cells;
  const sim::GridGeometry& g = world.grid.geometry();
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const uint32_t l = world.labels.LabelAt(sim::CellIndex{x, y});
      if (l != 0 && is_corridor[l] && world.grid.IsFree({x, y})) cells.push_back(g.CellToWorld({x, y}));
    }
  }
  if (cells.empty()) return InvalidArgument(world.name + ": no room of the plan reads as a corridor");
  const sim::JunctionTruth truth(world.grid, world.labels, corridors, options.truth);
  const sim::JunctionPoseSampler sampler(world.grid, world.labels, truth, options.poses);
  std::vector<std::unique_ptr<sim::LaserScanner>> lasers;
  for (const sim::ScannerModel& m : scanners) lasers.push_back(std::make_unique<sim::LaserScanner>(world.grid, m.scan));
  sim::Rng rng(options.seed);
  std::vector<sim::LabelledScan> out;
  for (int attempt = 0; static_cast<int>(out.size()) < options.scans && attempt < 100 * options.scans; ++attempt) {
    const Eigen::Vector2d near = cells[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(cells.size()) - 1))];
    const std::optional<sim::JunctionScanPose> pose = sampler.Sample(near, rng);
    if (!pose) continue;
    const size_t m = out.size() % scanners.size();
    out.push_back({sim::TakeJunctionScan(*lasers[m], scanners[m], world.grid, options.clutter, *pose, rng), pose->truth,
                   scanners[m].name, 0});
  }
  return out;
}

Result<JunctionFigures> EvaluateJunctions(const JunctionEvaluationOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  mapping::junctions::JunctionClassifierOptions classifier_options;
  classifier_options.model_path = options.model.string();
  auto classifier = mapping::junctions::CreateJunctionClassifier(classifier_options);
  if (!classifier.ok()) return classifier.status();
  Result<sim::World> world = LoadPlanWorld(options.plan, options.seed);
  if (!world.ok()) return world.status();
  Result<std::vector<sim::LabelledScan>> scans =
      SimulatePlanJunctionScans(*world, options, *ScannerModelsNamed(options.scanner));
  if (!scans.ok()) return scans.status();
  train::ScanClassification result = train::ClassifyLabelledScans(**classifier, *scans);
  JunctionFigures figures;
  figures.plan = world->name;
  figures.scans = static_cast<int>(scans->size());
  figures.confusion = result.confusion;
  figures.by_scanner = std::move(result.by_scanner);
  figures.skipped = result.skipped;
  return figures;
}

namespace {

void WriteConfusion(const train::JunctionConfusion& confusion, cli::JsonWriter& json) {
  json.BeginObject();
  for (const core::JunctionType t : train::kAllJunctionClasses) {
    json.Key(train::JunctionClassName(t)).BeginObject();
    for (const core::JunctionType p : train::kAllJunctionClasses) {
      json.Field(train::JunctionClassName(p), confusion.count(t, p));
    }
    json.EndObject();
  }
  json.EndObject();
}

}  // namespace

void WriteJunctionFigures(const JunctionFigures& figures, cli::JsonWriter& json) {
  json.Field("plan", figures.plan);
  json.Field("scans", figures.scans);
  json.Field("skipped", figures.skipped);
  json.Field("accuracy", figures.confusion.Accuracy());
  json.Field("accuracy_without_none", figures.confusion.AccuracyWithoutNone());
  json.Key("confusion");
  WriteConfusion(figures.confusion, json);
  json.Key("by_scanner").BeginObject();
  for (const auto& [name, confusion] : figures.by_scanner) {
    json.Key(name).BeginObject();
    json.Field("accuracy", confusion.Accuracy());
    json.Field("accuracy_without_none", confusion.AccuracyWithoutNone());
    json.Field("scans", confusion.total());
    json.EndObject();
  }
  json.EndObject();
}

}  // namespace placegraph::eval
