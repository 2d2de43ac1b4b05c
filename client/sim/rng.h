// A small seeded PRNG (xoshiro256** seeded by splitmix64) with uniform and normal helpers.
// The generator, landmarks and tours use it so their output is identical on every platform.
#ifndef PLACEGRAPH_CLIENT_SIM_RNG_H_
#define PLACEGRAPH_CLIENT_SIM_RNG_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace placegraph::sim {

// std::uniform_*_distribution are implementation-defined, so every draw here is made
// from integer arithmetic and exact double operations only.
class Rng {
 public:
  explicit Rng(uint64_t seed);

  // An independent stream for one concern (e.g. "doors"), so that changing how many
  // numbers one part draws does not shift the numbers another part gets.
  Rng Fork(uint64_t stream) const;

  uint64_t NextU64();
  // Uniform in [0, 1), 53 random bits.
  double UniformDouble();
  // Uniform in [lo, hi); lo <= hi.
  double Uniform(double lo, double hi);
  // Uniform integer in [lo, hi], both inclusive; lo <= hi. Unbiased (rejection).
  int64_t UniformInt(int64_t lo, int64_t hi);
  // Approximately standard normal (Irwin-Hall sum of 12 uniforms): no libm involved.
  double Normal();
  bool Bernoulli(double p) { return UniformDouble() < p; }

  // Fisher-Yates shuffle driven by this generator.
  template <typename T>
  void Shuffle(std::vector<T>& values) {
    for (size_t i = values.size(); i > 1; --i) {
      const size_t j = static_cast<size_t>(UniformInt(0, static_cast<int64_t>(i) - 1));
      std::swap(values[i - 1], values[j]);
    }
  }

 private:
  std::array<uint64_t, 4> state_;
  uint64_t seed_;
};

// One step of splitmix64: also a good 64-bit mixing function.
uint64_t SplitMix64(uint64_t& state);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_RNG_H_
