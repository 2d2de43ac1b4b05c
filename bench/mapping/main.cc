// placegraph-bench-mapping: the place segmenter's per-keyframe cost at 1k and at 1M keyframes
// in the map, measured in one run over the same synthetic floor; the figure is their ratio
// (target <= 1.5: the cost does not grow with the map). The last line is one JSON object.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/mapping/synthetic_floor.h"
#include "client/cli/flags.h"
#include "service/mapping/place_segmenter_factory.h"

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

int main(int argc, char** argv) {
  using namespace placegraph;
  cli::Flags flags;
  flags.DefineInt("small", 1000, 100, 100000000, "N", "map size of the baseline window");
  flags.DefineInt("large", 1000000, 1000, 100000000, "N", "map size of the measured window");
  flags.DefineInt("window", 1000, 10, 1000000, "N", "keyframes timed at each size");
  flags.DefineBool("help", "print this help");
  if (Status s = flags.Parse(std::vector<std::string>(argv + 1, argv + argc)); !s.ok()) {
    std::fprintf(stderr, "%s\n%s", s.message().c_str(), flags.Describe().c_str());
    return 2;
  }
  if (flags.GetBool("help")) {
    std::printf("usage: placegraph-bench-mapping [flags]\n%s", flags.Describe().c_str());
    return 0;
  }
  const uint64_t small = static_cast<uint64_t>(flags.GetInt("small"));
  const uint64_t large = static_cast<uint64_t>(flags.GetInt("large"));
  const uint64_t window = static_cast<uint64_t>(flags.GetInt("window"));
  if (large <= small + window) {
    std::fprintf(stderr, "--large must exceed --small + --window\n");
    return 2;
  }

  mapping::PlaceSegmenterOptions options;
  auto segmenter = mapping::CreatePlaceSegmenter(options);
  bench::SyntheticFloor floor({});
  // Keyframes are made ahead of each timed window so only the segmenter is timed.
  auto timed_window = [&](uint64_t count) {
    std::vector<core::Keyframe> batch;
    batch.reserve(count);
    for (uint64_t i = 0; i < count; ++i) batch.push_back(floor.Next());
    const auto start = Clock::now();
    for (const auto& k : batch) segmenter->AddKeyframe(k);
    return std::chrono::duration<double, std::micro>(Clock::now() - start).count() /
           static_cast<double>(count);
  };
  auto fill_to = [&](uint64_t size) {
    while (floor.produced() < size) segmenter->AddKeyframe(floor.Next());
  };

  std::printf("mapping benchmark: 360ST segmenter, synthetic floor, 3 robots\n");
  fill_to(small - window / 2);
  const double small_us = timed_window(window);
  std::printf("  per keyframe at %8llu keyframes: %8.2f us (baseline)\n",
              static_cast<unsigned long long>(small), small_us);
  const auto fill_start = Clock::now();
  fill_to(large - window / 2);
  const double fill_s = std::chrono::duration<double>(Clock::now() - fill_start).count();
  const double large_us = timed_window(window);
  size_t live = 0;
  for (const auto& [id, place] : segmenter->places()) live += place.merged_into == 0;
  std::printf("  per keyframe at %8llu keyframes: %8.2f us (%zu live places; filling took %.1f s)\n",
              static_cast<unsigned long long>(large), large_us, live, fill_s);
  const double ratio = large_us / small_us;
  std::printf("  ratio large / small = %.2f (target <= 1.5)\n", ratio);
  std::printf("{\"benchmark\":\"mapping\",\"small_keyframes\":%llu,\"large_keyframes\":%llu,"
              "\"small_us_per_keyframe\":%.3f,\"large_us_per_keyframe\":%.3f,\"ratio\":%.3f,"
              "\"target_ratio\":1.5,\"meets_target\":%s,\"live_places\":%zu}\n",
              static_cast<unsigned long long>(small), static_cast<unsigned long long>(large),
              small_us, large_us, ratio, ratio <= 1.5 ? "true" : "false", live);
  return 0;
}
