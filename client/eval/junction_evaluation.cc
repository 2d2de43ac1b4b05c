#include "client/eval/junction_evaluation.h"

#include <memory>

#include "client/eval/junction_scan_render.h"
#include "client/sim/junction_plan_scans.h"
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
  sim::JunctionScanSetOptions scan_options;
  scan_options.poses = options.poses;
  scan_options.clutter = options.clutter;
  scan_options.truth = options.truth;
  scan_options.scanners = scanners;
  sim::PlanScanDraw draw;
  draw.seed = options.seed;
  draw.scans = options.scans;
  return sim::DrawPlanJunctionScans(world, sim::PlanCorridorLabels(world, options.seed), scan_options, draw);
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
  if (!options.failures_png.empty()) {
    const std::vector<uint32_t> corridors = sim::PlanCorridorLabels(*world, options.seed);
    int drawn = 0;
    for (size_t i = 0; i < scans->size() && drawn < options.max_failure_pngs; ++i) {
      Result<core::JunctionType> type = (*classifier)->Classify((*scans)[i].scan);
      if (!type.ok() || *type == (*scans)[i].truth) continue;
      const std::filesystem::path png = options.failures_png / (world->name + "_" + std::to_string(i) + "_" +
                                                                 std::string(train::JunctionClassName((*scans)[i].truth)) +
                                                                 "_as_" + std::string(train::JunctionClassName(*type)) + ".png");
      if (Status s = RenderJunctionScan(*world, corridors, (*scans)[i], *type, png); !s.ok()) return s;
      ++drawn;
    }
  }
  JunctionFigures figures;
  figures.plan = world->name;
  figures.scans = static_cast<int>(scans->size());
  figures.confusion = result.confusion;
  figures.by_scanner = std::move(result.by_scanner);
  figures.skipped = result.skipped;
  return figures;
}

void WriteJunctionConfusion(const train::JunctionConfusion& confusion, cli::JsonWriter& json) {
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

void WriteJunctionFigures(const JunctionFigures& figures, cli::JsonWriter& json) {
  json.Field("plan", figures.plan);
  json.Field("scans", figures.scans);
  json.Field("skipped", figures.skipped);
  json.Field("accuracy", figures.confusion.Accuracy());
  json.Field("accuracy_without_none", figures.confusion.AccuracyWithoutNone());
  json.Key("confusion");
  WriteJunctionConfusion(figures.confusion, json);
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
