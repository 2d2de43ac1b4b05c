#include "service/mapping/st360/place_affinity.h"

#include <algorithm>
#include <cassert>

namespace placegraph::mapping::st360 {

void PlaceAffinity::Observe(uint64_t a, uint64_t b, double r_co) {
  if (a == b) {
    within_[a].sum += r_co;
    ++within_[a].pairs;
    return;
  }
  for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
    Stat& s = stats_[x][y];
    s.sum += r_co;
    ++s.pairs;
  }
}

void PlaceAffinity::Merge(uint64_t source, uint64_t target) {
  // Pairs between the two become pairs inside the survivor.
  Stat& w = within_[target];
  if (auto s = within_.find(source); s != within_.end()) {
    w.sum += s->second.sum;
    w.pairs += s->second.pairs;
    within_.erase(s);
  }
  const Stat between = Between(source, target);
  w.sum += between.sum;
  w.pairs += between.pairs;
  auto it = stats_.find(source);
  if (it == stats_.end()) return;
  std::unordered_map<uint64_t, Stat> moving = std::move(it->second);
  stats_.erase(it);
  for (const auto& [other, s] : moving) {
    stats_[other].erase(source);
    if (other == target) continue;
    for (auto [x, y] : {std::pair{target, other}, std::pair{other, target}}) {
      Stat& t = stats_[x][y];
      t.sum += s.sum;
      t.pairs += s.pairs;
    }
  }
  if (auto t = stats_.find(target); t != stats_.end()) t->second.erase(source);
}

PlaceAffinity::Stat PlaceAffinity::Between(uint64_t a, uint64_t b) const {
  auto it = stats_.find(a);
  if (it == stats_.end()) return {};
  auto jt = it->second.find(b);
  return jt == it->second.end() ? Stat{} : jt->second;
}

PlaceAffinity::Stat PlaceAffinity::Within(uint64_t a) const {
  auto it = within_.find(a);
  return it == within_.end() ? Stat{} : it->second;
}

std::vector<uint64_t> PlaceAffinity::Partners(uint64_t place) const {
  std::vector<uint64_t> result;
  if (auto it = stats_.find(place); it != stats_.end()) {
    for (const auto& [other, s] : it->second) result.push_back(other);
  }
  std::sort(result.begin(), result.end());
  return result;
}

}  // namespace placegraph::mapping::st360
