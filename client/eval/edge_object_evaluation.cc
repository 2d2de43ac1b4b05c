#include "client/eval/edge_object_evaluation.h"

#include <cmath>
#include <map>
#include <memory>
#include <variant>

#include "client/eval/junction_evaluation.h"
#include "client/sim/simulation_run.h"
#include "service/ingest/junction_mapper.h"
#include "service/mapping/edge_objects/gated_bearing_association.h"
#include "service/mapping/edge_objects/tracking_vector.h"
#include "service/mapping/junctions/junction_classifier_factory.h"
#include "service/mapping/sample_sequencer.h"

namespace placegraph::eval {
namespace {

namespace eo = mapping::edge_objects;

Result<sim::SimulationRun> Simulate(const sim::World& world, const RunOptions& options, uint64_t seed) {
  sim::SimulationOptions simulation = options.simulation;
  simulation.seed = seed;
  simulation.fleet.tour.num_robots = options.robots;
  simulation.fleet.robot.map_id = options.map_id;
  return sim::SimulateRun(world, simulation);
}

DetectionTruth TruthOf(const sim::SimulationRun& run) {
  DetectionTruth truth;
  for (const sim::RobotRun& robot : run.robots) {
    for (const sim::KeyframeTruth& k : robot.keyframes) truth[{robot.robot_id, k.keyframe_id}] = k.detection_object_ids;
  }
  return truth;
}

// Pairings of the detections of consecutive keyframes, per robot and class, labelled from the
// truth (§3.2's training set): r7, r8 from the same true object's previous step when there is one.
std::vector<eo::LabelledPairing> TrainingPairings(const sim::SimulationRun& run, size_t max_pairings) {
  std::vector<eo::LabelledPairing> same, different;
  for (const sim::RobotRun& robot : run.robots) {
    std::map<uint64_t, const core::DetectionSet*> sets;
    std::map<uint64_t, core::Pose> poses;
    for (const sim::SimulationEvent& e : robot.events) {
      if (const auto* d = e.detections()) sets[d->keyframe_id] = d;
      if (const auto* k = e.keyframe()) poses[k->keyframe_id] = k->pose;
    }
    std::map<uint64_t, const sim::KeyframeTruth*> truth;
    for (const sim::KeyframeTruth& k : robot.keyframes) truth[k.keyframe_id] = &k;
    std::map<uint32_t, Eigen::Vector2d> last_step;  // true object -> its previous displacement
    for (const auto& [id, set] : sets) {
      auto next = sets.find(id + 1);
      if (next == sets.end() || !poses.count(id) || !poses.count(id + 1) || !truth.count(id) || !truth.count(id + 1)) continue;
      const core::Pose& a = poses.at(id);
      const core::Pose& b = poses.at(id + 1);
      eo::KeyframeMotion motion;
      motion.distance_m = (b.translation - a.translation).head<2>().norm();
      motion.rotation_rad = std::remainder(b.yaw() - a.yaw(), 2 * M_PI);
      std::map<uint32_t, Eigen::Vector2d> steps;
      const std::vector<uint32_t>& ids_a = truth.at(id)->detection_object_ids;
      const std::vector<uint32_t>& ids_b = truth.at(id + 1)->detection_object_ids;
      for (size_t i = 0; i < set->detections.size(); ++i) {
        for (size_t j = 0; j < next->second->detections.size(); ++j) {
          const core::Detection& da = set->detections[i];
          const core::Detection& db = next->second->detections[j];
          if (da.class_id != db.class_id || i >= ids_a.size() || j >= ids_b.size()) continue;
          const bool one = ids_a[i] != 0 && ids_a[i] == ids_b[j];
          auto previous = last_step.find(ids_a[i]);
          const Eigen::Vector2d d = previous != last_step.end() && ids_a[i] != 0 ? previous->second : Eigen::Vector2d::Zero();
          (one ? same : different).push_back({eo::MakeTrackingVector(motion, da, db, d), one});
          if (one) steps[ids_a[i]] = eo::CentroidDisplacementPx(da, db);
        }
      }
      last_step = std::move(steps);
    }
  }
  // Half of each label at most, spread evenly over the run (the same run, the same set).
  std::vector<eo::LabelledPairing> out;
  for (const std::vector<eo::LabelledPairing>* label : {&same, &different}) {
    const size_t keep = std::min(label->size(), max_pairings / 2);
    for (size_t k = 0; k < keep; ++k) out.push_back((*label)[k * label->size() / keep]);
  }
  return out;
}

struct Mapped {
  std::vector<std::pair<std::string, eo::TrackedObject>> tracks;
  std::vector<PlacedPoint> objects;
  size_t edges = 0;
};

// The run through the daemon's sample order and junction mapper, as the mapping worker feeds it.
Result<Mapped> MapRun(const EvalRun& run, const eo::EdgeObjectOptions& options,
                      const eo::TrackAssociationInterface* association, const std::filesystem::path& model) {
  mapping::junctions::JunctionClassifierOptions classifier_options;
  classifier_options.model_path = model.string();
  auto classifier = mapping::junctions::CreateJunctionClassifier(classifier_options);
  if (!classifier.ok()) return classifier.status();
  auto layer = std::make_unique<mapping::junction_layer::JunctionLayer>(mapping::junction_layer::JunctionLayerOptions{},
                                                                         classifier->get());
  ingest::JunctionMapper mapper(run.map_id, std::move(layer), options, association);
  Mapped mapped;
  mapper.KeepEndedTracks(&mapped.tracks);
  mapping::SampleSequencer sequencer{mapping::SampleSequencerOptions{}};
  const auto take = [&](std::vector<mapping::SampleSequencer::Sample> released) {
    for (auto& sample : released) {
      if (const auto* k = std::get_if<core::Keyframe>(&sample)) mapper.AddKeyframe(*k);
      if (const auto* d = std::get_if<core::DetectionSet>(&sample)) mapper.AddDetections(*d);
      if (const auto* s = std::get_if<core::Scan>(&sample)) mapper.AddScan(*s);
    }
  };
  for (const RunSample& sample : run.samples) {
    take(sequencer.Add(std::visit([](const auto& x) -> mapping::SampleSequencer::Sample { return x; }, sample)));
  }
  take(sequencer.Drain());
  mapper.Flush();
  const eo::EdgeObjectLayer& objects = mapper.edge_objects();
  for (const core::EdgeObject& o : objects.store().Objects(objects.geometry_of())) {
    const std::optional<eo::EdgeGeometry> edge = objects.geometry_of()(o.edge_id);
    const Eigen::Vector2d u = (edge->to - edge->from).normalized();
    const Eigen::Vector2d left(-u.y(), u.x());
    mapped.objects.push_back({o.class_id, edge->from + o.d_n_m * u + o.d_e_m * left});
  }
  mapped.edges = mapper.layer().edges().size();
  return mapped;
}

}  // namespace

EdgeObjectEvaluationOptions::EdgeObjectEvaluationOptions() : junction_model(DefaultJunctionModelPath()) {
  run.robots = 3;
  run.map_id = "edge-objects";
}

Status EdgeObjectEvaluationOptions::Validate() const {
  for (const Status& s : {run.Validate(), run.simulation.Validate(), objects.Validate(), svm.Validate()}) {
    if (!s.ok()) return s;
  }
  if (!(match_radius_m > 0)) return InvalidArgument("edge-objects: match_radius_m must be > 0");
  if (max_training_pairings < 2) return InvalidArgument("edge-objects: max_training_pairings must be >= 2");
  return Status::Ok();
}

Result<EdgeObjectEvaluation> EvaluateEdgeObjects(const sim::World& world, const EdgeObjectEvaluationOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  auto training = Simulate(world, options.run, options.run.seed + options.training_seed_offset);
  if (!training.ok()) return training.status();
  const std::vector<eo::LabelledPairing> pairings = TrainingPairings(*training, options.max_training_pairings);
  auto svm = eo::SvmTrackAssociation::Train(pairings, options.svm, options.objects);
  if (!svm.ok()) return svm.status();
  if (!options.save_svm.empty()) {
    if (Status s = (*svm)->Save(options.save_svm); !s.ok()) return s;
  }

  auto simulated = Simulate(world, options.run, options.run.seed);
  if (!simulated.ok()) return simulated.status();
  const DetectionTruth truth = TruthOf(*simulated);
  std::vector<PlacedPoint> true_objects;
  for (const sim::ObjectTruth& o : simulated->truth.objects) true_objects.push_back({o.class_id, o.position});
  const EvalRun run = ToEvalRun(*simulated);

  EdgeObjectEvaluation evaluation;
  evaluation.training_pairings = pairings.size();
  evaluation.keyframes = run.keyframe_order.size();
  evaluation.true_objects = true_objects.size();
  const eo::GatedBearingAssociation gated(options.objects);
  const std::pair<const char*, const eo::TrackAssociationInterface*> rules[] = {{"gated_bearing", &gated},
                                                                                 {"svm", svm->get()}};
  for (const auto& [name, association] : rules) {
    auto mapped = MapRun(run, options.objects, association, options.junction_model);
    if (!mapped.ok()) return mapped.status();
    AssociationScore score;
    score.name = name;
    score.links = ScoreLinks(mapped->tracks, truth, options.objects.max_gap_keyframes);
    score.positions = ScorePositions(mapped->objects, true_objects, options.match_radius_m);
    score.tracks = mapped->tracks.size();
    evaluation.corridor_edges = mapped->edges;
    evaluation.rules.push_back(score);
  }
  const AssociationScore* best = &evaluation.rules[0];
  for (const AssociationScore& r : evaluation.rules) {
    // More objects found, then the smaller error: an association that finds nothing is not better.
    if (r.positions.matched > best->positions.matched ||
        (r.positions.matched == best->positions.matched && r.positions.median_error_m < best->positions.median_error_m)) {
      best = &r;
    }
  }
  evaluation.best = best->name;
  return evaluation;
}

}  // namespace placegraph::eval
