#include "client/train/junction_training.h"

#include <iterator>
#include <utility>

#include "client/sim/junction_plan_scans.h"
#include "client/sim/world.h"
#include "client/train/path_junction_scans.h"

namespace placegraph::train {

namespace junctions = mapping::junctions;

std::vector<std::string> TuningPlanNames() {
  return {"Freiburg52_scan", "NLB", "lab_b_scan", "lab_c_scan", "lab_ipa", "office_a", "office_d", "office_h"};
}

Status JunctionTrainingOptions::Validate() const {
  if (!plans.empty() && (plan_scans_per_class < 1 || plan_none_scans < 1)) {
    return InvalidArgument("junction training: plan_scans_per_class and plan_none_scans must be >= 1");
  }
  if (path_junction_scans < 0 || path_none_scans < 0) {
    return InvalidArgument("junction training: path_junction_scans and path_none_scans must be >= 0");
  }
  for (const Status& s : {scans.Validate(), signature.Validate(), selection.Validate(), parameters.Validate()}) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Result<SignatureSet> SignaturesOf(const std::vector<sim::LabelledScan>& scans,
                                  const junctions::ScanSignatureOptions& signature) {
  SignatureSet out;
  out.samples.reserve(scans.size());
  for (const sim::LabelledScan& s : scans) {
    Result<std::vector<float>> d = junctions::ScanSignature(s.scan, signature);
    if (!d.ok()) {
      if (d.status().code() != ErrorCode::kInvalidArgument) return d.status();
      ++out.skipped;  // the set's scans are well formed: too few usable beams
      continue;
    }
    out.samples.push_back({std::move(d).value(), s.truth});
  }
  return out;
}

Result<std::vector<sim::LabelledScan>> TrainingScans(const JunctionTrainingOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  Result<std::vector<sim::LabelledScan>> scans = sim::GenerateJunctionScanSet(options.scans);
  if (!scans.ok()) return scans.status();
  for (size_t i = 0; i < options.plans.size(); ++i) {
    const std::filesystem::path& plan = options.plans[i];
    Result<sim::World> world =
        sim::LoadFloorPlanWorld(plan, sim::LandmarkOptions{}, sim::GroundTruthPathFor(plan), /*resolution=*/0.05);
    if (!world.ok()) return world.status();
    sim::PlanScanDraw draw;
    draw.seed = options.scans.seed + i;
    draw.scans = 4 * options.plan_scans_per_class + options.plan_none_scans;
    draw.none_share = static_cast<double>(options.plan_none_scans) / draw.scans;
    draw.balanced = true;
    draw.building = options.scans.buildings + static_cast<int>(i);
    const std::vector<uint32_t> corridors = sim::PlanCorridorLabels(*world, /*seed=*/1);
    Result<std::vector<sim::LabelledScan>> drawn = sim::DrawPlanJunctionScans(*world, corridors, options.scans, draw);
    if (!drawn.ok()) return drawn.status();
    scans->insert(scans->end(), std::make_move_iterator(drawn->begin()), std::make_move_iterator(drawn->end()));
    if (options.path_junction_scans + options.path_none_scans == 0) continue;
    PathScanDraw path;
    path.seed = 1000 + i;  // tours of their own: the eval's fleet drives seed 1
    path.building = draw.building;
    path.junction_scans = options.path_junction_scans;
    path.none_scans = options.path_none_scans;
    Result<std::vector<sim::LabelledScan>> walked = DrawPathJunctionScans(*world, corridors, options.scans, path);
    if (!walked.ok()) return walked.status();
    scans->insert(scans->end(), std::make_move_iterator(walked->begin()), std::make_move_iterator(walked->end()));
  }
  return scans;
}

Result<TrainedJunctionModel> TrainJunctionModel(const JunctionTrainingOptions& options) {
  Result<std::vector<sim::LabelledScan>> scans = TrainingScans(options);
  if (!scans.ok()) return scans.status();
  Result<SignatureSet> set = SignaturesOf(*scans, options.signature);
  if (!set.ok()) return set.status();
  TrainedJunctionModel out;
  out.skipped = set->skipped;
  for (const auto& s : set->samples) ++out.class_counts[static_cast<size_t>(s.type)];
  junctions::SvmParameters parameters = options.parameters;
  if (options.cross_validate) {
    Result<junctions::ModelSelection> selection =
        junctions::SelectSvmParameters(set->samples, options.signature, options.selection);
    if (!selection.ok()) return selection.status();
    parameters = selection->best;
    out.selection = std::move(selection).value();
  }
  auto classifier = junctions::SvmJunctionClassifier::Train(set->samples, options.signature, parameters);
  if (!classifier.ok()) return classifier.status();
  out.classifier = std::move(classifier).value();
  return out;
}

}  // namespace placegraph::train
