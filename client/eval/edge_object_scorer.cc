#include "client/eval/edge_object_scorer.h"

#include <algorithm>
#include <set>
#include <tuple>

namespace placegraph::eval {
namespace {

uint32_t TrueId(const DetectionTruth& truth, const std::string& robot, uint64_t keyframe, size_t index) {
  auto it = truth.find({robot, keyframe});
  if (it == truth.end() || index >= it->second.size()) return 0;
  return it->second[index];
}

}  // namespace

LinkScore ScoreLinks(const std::vector<std::pair<std::string, mapping::edge_objects::TrackedObject>>& tracks,
                     const DetectionTruth& truth, int max_gap_keyframes) {
  LinkScore score;
  for (const auto& [robot, track] : tracks) {
    for (size_t i = 1; i < track.members.size(); ++i) {
      const uint32_t a = TrueId(truth, robot, track.members[i - 1].first, track.members[i - 1].second);
      const uint32_t b = TrueId(truth, robot, track.members[i].first, track.members[i].second);
      ++score.links;
      if (a != 0 && a == b) ++score.correct;
    }
  }
  // Per robot and object, the keyframes it was detected in, in order.
  std::map<std::pair<std::string, uint32_t>, std::vector<uint64_t>> seen;
  for (const auto& [key, ids] : truth) {
    for (uint32_t id : std::set<uint32_t>(ids.begin(), ids.end())) {
      if (id != 0) seen[{key.first, id}].push_back(key.second);
    }
  }
  for (auto& [key, keyframes] : seen) {
    std::sort(keyframes.begin(), keyframes.end());
    for (size_t i = 1; i < keyframes.size(); ++i) {
      if (keyframes[i] - keyframes[i - 1] <= static_cast<uint64_t>(max_gap_keyframes)) ++score.true_links;
    }
  }
  score.precision = score.links == 0 ? 0.0 : static_cast<double>(score.correct) / score.links;
  score.recall = score.true_links == 0 ? 0.0 : std::min(1.0, static_cast<double>(score.correct) / score.true_links);
  return score;
}

PositionScore ScorePositions(const std::vector<PlacedPoint>& stored, const std::vector<PlacedPoint>& truth,
                             double radius_m) {
  std::vector<std::tuple<double, size_t, size_t>> candidates;
  for (size_t s = 0; s < stored.size(); ++s) {
    for (size_t t = 0; t < truth.size(); ++t) {
      if (stored[s].class_id != truth[t].class_id) continue;
      const double d = (stored[s].position - truth[t].position).norm();
      if (d <= radius_m) candidates.emplace_back(d, s, t);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> stored_taken(stored.size()), truth_taken(truth.size());
  std::vector<double> errors;
  for (const auto& [d, s, t] : candidates) {
    if (stored_taken[s] || truth_taken[t]) continue;
    stored_taken[s] = truth_taken[t] = true;
    errors.push_back(d);
  }
  PositionScore score;
  score.objects = stored.size();
  score.matched = errors.size();
  score.precision = stored.empty() ? 0.0 : static_cast<double>(errors.size()) / stored.size();
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end());
    score.median_error_m = errors[errors.size() / 2];
    double sum = 0;
    for (double e : errors) sum += e;
    score.mean_error_m = sum / errors.size();
  }
  return score;
}

}  // namespace placegraph::eval
