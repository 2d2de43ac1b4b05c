#include "service/mapping/place_category_guesser.h"

#include <algorithm>
#include <cassert>
#include <utility>

#include "service/core/coco_classes.h"

namespace placegraph::mapping {
namespace {

// What each category's objects are, as COCO names with the weight of each seen instance: the
// common furniture of such rooms, strongest for objects that hardly occur anywhere else.
struct Cue {
  std::string_view coco_name;
  double weight;
};
const std::vector<std::pair<std::string_view, std::vector<Cue>>>& CueTable() {
  static const std::vector<std::pair<std::string_view, std::vector<Cue>>> table = {
      {"kitchen", {{"refrigerator", 3}, {"microwave", 3}, {"oven", 3}, {"toaster", 3}, {"sink", 0.5},
                   {"bowl", 0.5}, {"cup", 0.2}}},
      {"washroom", {{"toilet", 4}, {"toothbrush", 3}, {"hair drier", 3}, {"sink", 0.8}}},
      {"office", {{"keyboard", 1.5}, {"mouse", 1.5}, {"laptop", 1}, {"tv", 0.5}, {"book", 0.5},
                  {"dining table", 0.3}, {"chair", 0.3}}},
      {"meeting_room", {{"chair", 0.9}, {"dining table", 0.5}, {"tv", 0.3}}},
      {"lab", {{"scissors", 2}, {"bottle", 0.5}, {"keyboard", 0.5}, {"tv", 0.5}, {"dining table", 0.5}}},
      {"hall", {{"couch", 3}, {"bench", 1.5}, {"potted plant", 0.5}}},
      {"storage", {{"suitcase", 3}, {"backpack", 2}, {"vase", 1}, {"book", 0.5}}},
      {"corridor", {{"fire hydrant", 2}, {"bench", 0.5}, {"potted plant", 0.5}}},
  };
  return table;
}

}  // namespace

Status PlaceCategoryOptions::Validate() const {
  if (!(corridor_min_length_m > 0.0)) return InvalidArgument("corridor_min_length_m must be > 0");
  if (!(network_min_length_m > 0.0)) return InvalidArgument("network_min_length_m must be > 0");
  if (!(corridor_min_elongation >= 1.0)) return InvalidArgument("corridor_min_elongation must be >= 1");
  if (!(corridor_override_evidence > 0.0)) return InvalidArgument("corridor_override_evidence must be > 0");
  if (!(min_evidence > 0.0)) return InvalidArgument("min_evidence must be > 0");
  if (count_cap < 1) return InvalidArgument("count_cap must be >= 1");
  if (min_cue_classes < 1) return InvalidArgument("min_cue_classes must be >= 1");
  if (min_sightings < 1) return InvalidArgument("min_sightings must be >= 1");
  return Status::Ok();
}

const std::vector<std::string_view>& PlaceCategoryGuesser::Categories() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n;
    for (const auto& [name, cues] : CueTable()) n.push_back(name);
    return n;
  }();
  return names;
}

PlaceCategoryGuesser::PlaceCategoryGuesser(const PlaceCategoryOptions& options) : options_(options) {
  assert(options.Validate().ok());
  for (const auto& [name, cues] : CueTable()) {
    Weights& w = weights_.emplace_back();
    w.fill(0.0);
    for (const Cue& cue : cues) {
      const std::optional<uint16_t> id = core::CocoClassId(cue.coco_name);
      assert(id && "cue table names a COCO class");
      w[*id] = cue.weight;
    }
  }
}

std::string PlaceCategoryGuesser::Guess(const core::Place& place) const {
  const std::vector<std::string_view>& names = Categories();
  size_t best = names.size();
  double best_score = 0.0;
  for (size_t c = 0; c < weights_.size(); ++c) {
    double score = 0.0;
    int classes = 0;
    for (size_t k = 0; k < place.object_counts.size(); ++k) {
      if (weights_[c][k] == 0.0 || place.object_counts[k] == 0) continue;
      if (place.object_sightings[k] < static_cast<uint32_t>(options_.min_sightings)) continue;
      score += weights_[c][k] * std::min<uint32_t>(place.object_counts[k], options_.count_cap);
      ++classes;
    }
    // One class alone may be a detector's false positive or a glimpse through a door.
    if (classes < options_.min_cue_classes) continue;
    if (score > best_score) best = c, best_score = score;  // ties keep the earlier category
  }
  if (!place.extent.isEmpty()) {
    const Eigen::Vector2d size = place.extent.sizes();
    const double length = size.maxCoeff(), width = std::max(size.minCoeff(), 0.1);
    // A corridor network (L, T, ring) is not narrow in its bounding box, but no room is that long:
    // what it saw through its doors sums up to any room's evidence. Only a hall can be that big.
    const bool strong_hall = best < names.size() && names[best] == "hall" &&
                             best_score >= options_.corridor_override_evidence;
    if (length >= options_.network_min_length_m && !strong_hall) return "corridor";
    const bool corridor_shaped =
        length >= options_.corridor_min_length_m && length / width >= options_.corridor_min_elongation;
    if (corridor_shaped && best_score < options_.corridor_override_evidence) return "corridor";
  }
  return best_score >= options_.min_evidence ? std::string(names[best]) : std::string();
}

}  // namespace placegraph::mapping
