#include "client/eval/junction_map_in_process.h"

#include <optional>
#include <variant>
#include <vector>

#include "client/eval/default_segmenter.h"
#include "client/eval/eval_run.h"
#include "service/mapping/corridor_place_admission.h"
#include "service/mapping/junction_layer/junction_layer.h"
#include "service/mapping/junction_layer/observation_placement.h"
#include "service/mapping/junctions/junction_classifier_factory.h"
#include "service/mapping/place_category_guesser.h"
#include "service/mapping/sample_sequencer.h"

namespace placegraph::eval {
namespace {

namespace jl = mapping::junction_layer;

// A straight scan's placed position and what it was read as.
struct Reading {
  Eigen::Vector2d at;
  core::JunctionType type;
};

constexpr double kNearReadingM = 2.5;  // the pose sampler's before_centre_m: where a junction is read from

bool AnyWithin(const std::vector<Reading>& readings, const Eigen::Vector2d& p, double r, bool junction_only) {
  for (const Reading& x : readings) {
    if (junction_only && x.type == core::JunctionType::kNone) continue;
    if ((x.at - p).norm() <= r) return true;
  }
  return false;
}

// The first cause of JunctionMissCauses that holds for the unmatched true junction `t`.
void CountMiss(const JunctionPoint& t, const JunctionMapEvaluation& e, const jl::JunctionLayer& layer,
               const jl::JunctionClusteringOptions& clustering, const std::function<bool(const core::KeyframeRef&)>& admit,
               const std::vector<Reading>& readings, double radius, JunctionMissCauses& misses) {
  for (const JunctionPoint& b : e.built) {
    if ((b.position - t.position).norm() <= 2 * radius) {
      ++misses.unmatched_near;
      return;
    }
  }
  const jl::Cluster* best = nullptr;
  for (const auto& [id, c] : layer.clusters().clusters()) {
    if (c.junction_id != 0 || (c.centroid() - t.position).norm() > radius) continue;
    if (best == nullptr || c.counts[static_cast<size_t>(c.type())] > best->counts[static_cast<size_t>(best->type())]) {
      best = &c;
    }
  }
  if (best != nullptr) {
    if (best->counts[static_cast<size_t>(best->type())] < static_cast<uint32_t>(clustering.n_min)) {
      ++misses.below_n_min;
    } else if (best->total() < clustering.min_support * best->exposures) {
      ++misses.low_support;
    } else if (!admit(best->keyframe)) {
      ++misses.not_admitted;
    } else {
      ++misses.below_n_min;  // qualifies now but was never reconsidered: counted with the short ones
    }
    return;
  }
  if (AnyWithin(readings, t.position, kNearReadingM, /*junction_only=*/true)) {
    ++misses.no_cluster;
  } else if (AnyWithin(readings, t.position, kNearReadingM, /*junction_only=*/false)) {
    ++misses.read_as_none;
  } else {
    ++misses.no_straight_scan;
  }
}

}  // namespace

Result<JunctionMapEvaluation> MapJunctionsInProcess(const sim::World& world, const JunctionMapEvaluationOptions& options,
                                                   const jl::JunctionLayerOptions& layer_options,
                                                   const std::filesystem::path& model) {
  if (Status s = options.Validate(); !s.ok()) return s;
  if (Status s = layer_options.Validate(); !s.ok()) return s;
  auto run = SimulateEvalRun(world, options.run);
  if (!run.ok()) return run.status();
  mapping::junctions::JunctionClassifierOptions classifier_options;
  classifier_options.model_path = model.string();
  auto classifier = mapping::junctions::CreateJunctionClassifier(classifier_options);
  if (!classifier.ok()) return classifier.status();
  auto segmenter = CreateDefaultSegmenter(mapping::st360::Ablation::kNone);
  if (!segmenter.ok()) return segmenter.status();
  const mapping::PlaceCategoryGuesser guesser;
  const auto admit = mapping::CorridorPlaceAdmission(
      **segmenter, [&guesser](const core::Place& place) { return place.category.empty() ? guesser.Guess(place) : place.category; });
  jl::JunctionLayer layer(layer_options, classifier->get());
  layer.SetAdmission(admit);

  std::vector<Reading> readings;
  const auto add_scan = [&](const core::Scan& scan) {
    (*segmenter)->AddScan(scan);
    jl::ScanPose pose{scan.robot_id, scan.scan_id, scan.stamp_ns,
                      Eigen::Vector2d(scan.pose.translation.x(), scan.pose.translation.y()), scan.pose.yaw(),
                      {scan.robot_id, scan.keyframe_id}, std::nullopt};
    pose.observed_at = jl::PlaceObservation(scan, pose.position, pose.yaw, layer_options.placement);
    layer.Step(pose, [&]() -> std::optional<core::JunctionType> {
      Result<core::JunctionType> type = (*classifier)->Classify(scan);
      if (!type.ok()) return std::nullopt;
      readings.push_back({*pose.observed_at, *type});
      return *type;
    });
  };
  mapping::SampleSequencer sequencer{mapping::SampleSequencerOptions{}};
  const auto take = [&](std::vector<mapping::SampleSequencer::Sample> released) {
    for (auto& sample : released) {
      if (const auto* k = std::get_if<core::Keyframe>(&sample)) (*segmenter)->AddKeyframe(*k);
      if (const auto* d = std::get_if<core::DetectionSet>(&sample)) (*segmenter)->AddDetections(*d);
      if (const auto* c = std::get_if<core::LoopClosure>(&sample)) (*segmenter)->AddLoopClosure(*c);
      if (const auto* s = std::get_if<core::Scan>(&sample)) add_scan(*s);
    }
  };
  for (const RunSample& sample : run->samples) {
    take(sequencer.Add(std::visit([](const auto& x) -> mapping::SampleSequencer::Sample { return x; }, sample)));
  }
  take(sequencer.Drain());
  (*segmenter)->Flush();
  JunctionMapEvaluation out;
  for (const auto& [id, j] : layer.junctions()) out.built.push_back({j.type, j.position});
  if (Status s = ScoreBuiltJunctions(world, options, *run, out); !s.ok()) return s;
  std::vector<bool> matched(out.truth.size(), false);
  for (const auto& [b, t] : out.score.matches) matched[t] = true;
  out.misses.emplace();
  for (size_t t = 0; t < matched.size(); ++t) {
    if (!matched[t]) {
      CountMiss(out.truth[t], out, layer, layer_options.clustering, admit, readings, options.scorer.match_radius_m,
                *out.misses);
    }
  }
  return out;
}

}  // namespace placegraph::eval
