#include "client/eval/place_scorer.h"

#include <cstddef>
#include <map>
#include <set>

namespace placegraph::eval {
namespace {

// Per node, keyframe counts per room, and when it first appeared.
struct NodeTally {
  size_t first_seen = 0;
  uint32_t keyframes = 0;
  std::map<uint32_t, uint32_t> per_room;  // room label (non-zero) -> keyframes
};

NodeVerdict Judge(uint64_t place_id, const NodeTally& tally) {
  NodeVerdict verdict;
  verdict.place_id = place_id;
  verdict.keyframes = tally.keyframes;
  // Ascending labels with a strict ">" keep the lower label on a tie.
  for (const auto& [room, count] : tally.per_room) {
    if (count > verdict.room_keyframes) {
      verdict.room = room;
      verdict.room_keyframes = count;
    }
  }
  return verdict;
}

}  // namespace

PlaceScore ScorePlaces(const std::vector<ScoredKeyframe>& keyframes) {
  std::set<uint32_t> visited;
  std::map<uint64_t, NodeTally> tallies;
  for (size_t i = 0; i < keyframes.size(); ++i) {
    const ScoredKeyframe& k = keyframes[i];
    if (k.true_room != 0) visited.insert(k.true_room);
    if (k.place_id == 0) continue;
    auto [it, inserted] = tallies.try_emplace(k.place_id);
    if (inserted) it->second.first_seen = i;
    ++it->second.keyframes;
    if (k.true_room != 0) ++it->second.per_room[k.true_room];
  }

  std::map<size_t, NodeVerdict> by_first_seen;
  for (const auto& [place_id, tally] : tallies) by_first_seen.emplace(tally.first_seen, Judge(place_id, tally));

  PlaceScore score;
  std::set<uint32_t> matched;
  for (auto& [first_seen, verdict] : by_first_seen) {
    verdict.true_positive = verdict.room != 0 && matched.insert(verdict.room).second;
    ++(verdict.true_positive ? score.tp : score.fp);
    score.nodes.push_back(verdict);
  }
  score.ntn = static_cast<int64_t>(tallies.size());
  score.rtn = static_cast<int64_t>(visited.size());
  score.fn = score.rtn - score.tp;
  if (score.ntn > 0) score.precision = static_cast<double>(score.tp) / static_cast<double>(score.ntn);
  if (score.rtn > 0) {
    score.recall = static_cast<double>(score.tp) / static_cast<double>(score.rtn);
    score.rr = static_cast<double>(score.ntn - score.rtn) / static_cast<double>(score.rtn);
  }
  return score;
}

}  // namespace placegraph::eval
