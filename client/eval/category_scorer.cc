#include "client/eval/category_scorer.h"

namespace placegraph::eval {

CategoryScore ScoreCategories(const PlaceScore& score, const std::map<uint64_t, std::string>& category_of,
                              const std::map<uint32_t, std::string>& room_categories) {
  CategoryScore result;
  for (const NodeVerdict& node : score.nodes) {
    if (!node.true_positive) continue;
    auto truth = room_categories.find(node.room);
    if (truth == room_categories.end() || truth->second.empty()) continue;
    ++result.judged;
    auto guess = category_of.find(node.place_id);
    const std::string none;
    const std::string& g = guess == category_of.end() ? none : guess->second;
    if (g.empty()) ++result.unknown;
    if (g == truth->second) ++result.right;
  }
  if (result.judged > 0) result.accuracy = static_cast<double>(result.right) / static_cast<double>(result.judged);
  return result;
}

}  // namespace placegraph::eval
