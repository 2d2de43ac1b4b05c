#include "service/mapping/place_category_layer.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace placegraph::mapping {

PlaceCategoryLayer::PlaceCategoryLayer(std::vector<std::string> names, const CategoryFilterOptions& options)
    : names_(std::move(names)), options_(options) {
  assert(!names_.empty() && options_.Validate(names_.size()).ok());
}

bool PlaceCategoryLayer::Add(const core::KeyframeRef& keyframe, int64_t stamp_ns,
                             const std::vector<float>& probabilities) {
  assert(probabilities.size() == names_.size());
  if (vectors_.count(keyframe)) return false;
  vectors_[keyframe] = {stamp_ns, std::vector<double>(probabilities.begin(), probabilities.end())};
  return true;
}

std::optional<PlaceCategoryLayer::Label> PlaceCategoryLayer::LabelOf(uint64_t place_id,
                                                                     const std::vector<core::KeyframeRef>& keyframes) {
  std::vector<std::pair<Order, const std::vector<double>*>> held;
  for (const core::KeyframeRef& k : keyframes) {
    if (auto it = vectors_.find(k); it != vectors_.end()) held.push_back({{it->second.first, k}, &it->second.second});
  }
  if (held.empty()) {
    filtered_.erase(place_id);
    return std::nullopt;
  }
  std::sort(held.begin(), held.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  auto it = filtered_.find(place_id);
  // Go on from the remembered filter only when it took exactly the first of these vectors.
  const bool continues = it != filtered_.end() && it->second.taken.size() <= held.size() &&
                         std::equal(it->second.taken.begin(), it->second.taken.end(), held.begin(),
                                    [](const Order& order, const auto& h) { return order == h.first; });
  if (!continues) {
    it = filtered_.insert_or_assign(place_id, Filtered{{}, PlaceCategoryFilter(names_.size(), options_)}).first;
  }
  Filtered& f = it->second;
  for (size_t i = f.taken.size(); i < held.size(); ++i) {
    f.filter.Update(*held[i].second);
    f.taken.push_back(held[i].first);
  }
  const size_t category = f.filter.MapCategory();
  return Label{names_[category], f.filter.posterior()[category], static_cast<uint32_t>(held.size())};
}

}  // namespace placegraph::mapping
