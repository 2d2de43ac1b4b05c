// How alike two places look where they meet: the mean co-visibility ratio (360ST Eq. 1) of
// keyframe pairs, one in each place, that stand close together. The segmenter records a pair for
// every new keyframe and its surrounding frames; the global merge reads it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_PLACE_AFFINITY_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_PLACE_AFFINITY_H_

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace placegraph::mapping::st360 {

class PlaceAffinity {
 public:
  struct Stat {
    double sum = 0.0;  // of R_Co over the pairs
    uint32_t pairs = 0;
    double mean() const { return pairs == 0 ? 0.0 : sum / pairs; }
  };

  // One close pair of keyframes in live places `a` and `b` with co-visibility `r_co`; a == b is a
  // pair inside one place.
  void Observe(uint64_t a, uint64_t b, double r_co);
  // Live `source` merged into `target`: its pairs become the target's (pairs between the two vanish).
  void Merge(uint64_t source, uint64_t target);

  Stat Between(uint64_t a, uint64_t b) const;
  Stat Within(uint64_t a) const;
  // The places `place` has pairs with, ascending.
  std::vector<uint64_t> Partners(uint64_t place) const;

 private:
  std::unordered_map<uint64_t, std::unordered_map<uint64_t, Stat>> stats_;  // both directions
  std::unordered_map<uint64_t, Stat> within_;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_PLACE_AFFINITY_H_
