// placegraph-bench-mapping: the place segmenter's per-keyframe cost at 1k and at 1M keyframes
// in the map, measured in one run over the same synthetic floor; the figure is their ratio
// (target <= 1.5: the cost does not grow with the map). The last line is one JSON object.
//
// The two sizes are timed in alternating rounds (a fresh small map each round, the large map
// going on), and each figure is the median over rounds of the thread's CPU time, so other
// processes on a noisy machine neither inflate one size nor the other.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench/common/flag_exit.h"
#include "bench/common/median.h"
#include "bench/common/process_memory.h"
#include "bench/mapping/synthetic_floor.h"
#include "service/options/flags.h"
#include "service/mapping/place_segmenter_factory.h"

namespace {

using Clock = std::chrono::steady_clock;

// CPU time of this thread: time the machine gave to other processes is not counted.
double ThreadCpuMicros() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) / 1e3;
}
using placegraph::bench::SyntheticFloor;
using placegraph::mapping::PlaceSegmenterInterface;

placegraph::mapping::PlaceSegmenterOptions SegmenterOptions(bool keep_landmarks) {
  placegraph::mapping::PlaceSegmenterOptions options;
  options.st360.release_landmarks = !keep_landmarks;
  return options;
}

placegraph::bench::SyntheticFloorOptions FloorOptions(int patrol_rows) {
  placegraph::bench::SyntheticFloorOptions options;
  options.rows = patrol_rows;
  return options;
}

// A segmenter fed from its own copy of the floor.
struct GrowingMap {
  GrowingMap(bool keep_landmarks, int patrol_rows)
      : segmenter(placegraph::mapping::CreatePlaceSegmenter(SegmenterOptions(keep_landmarks))),
        floor(FloorOptions(patrol_rows)) {}
  std::unique_ptr<PlaceSegmenterInterface> segmenter;
  SyntheticFloor floor;

  void FillTo(uint64_t size) {
    while (floor.produced() < size) segmenter->AddKeyframe(floor.Next());
  }
  // CPU microseconds per keyframe over the next `count`; they are made first so only the segmenter
  // is timed.
  double TimeNext(uint64_t count) {
    std::vector<placegraph::core::Keyframe> batch;
    batch.reserve(count);
    for (uint64_t i = 0; i < count; ++i) batch.push_back(floor.Next());
    const double start = ThreadCpuMicros();
    for (const auto& k : batch) segmenter->AddKeyframe(k);
    return (ThreadCpuMicros() - start) / static_cast<double>(count);
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace placegraph;
  options::Flags flags;
  flags.DefineInt("small", 1000, 100, 100000000, "N", "map size of the baseline window");
  flags.DefineInt("large", 1000000, 1000, 100000000, "N", "map size of the measured window");
  flags.DefineInt("window", 1000, 10, 1000000, "N", "keyframes timed at each size in each round");
  flags.DefineInt("rounds", 7, 1, 1000, "N", "alternating rounds; each figure is their median");
  flags.DefineInt("patrol-rows", 0, 0, 1000000, "N", "0: an endless floor; else N rows swept again and again");
  flags.DefineBool("keep-landmarks", "keep every keyframe's landmark ids (release_landmarks off)");
  flags.DefineBool("help", "print this help");
  if (auto code = bench::ParseFlagsOrExit(flags, argc, argv, "placegraph-bench-mapping")) return *code;
  const uint64_t small = static_cast<uint64_t>(flags.GetInt("small"));
  const uint64_t large = static_cast<uint64_t>(flags.GetInt("large"));
  const uint64_t window = static_cast<uint64_t>(flags.GetInt("window"));
  const int rounds = static_cast<int>(flags.GetInt("rounds"));
  if (small <= window / 2 || large <= small + window * static_cast<uint64_t>(rounds)) {
    std::fprintf(stderr, "need --small > --window / 2 and --large > --small + --window * --rounds\n");
    return 2;
  }

  std::printf("mapping benchmark: 360ST segmenter, synthetic floor, 3 robots, %d rounds of %llu keyframes\n",
              rounds, static_cast<unsigned long long>(window));
  const bool keep_landmarks = flags.GetBool("keep-landmarks");
  const int patrol_rows = static_cast<int>(flags.GetInt("patrol-rows"));
  GrowingMap large_map(keep_landmarks, patrol_rows);
  const auto fill_start = Clock::now();
  // The large map's rounds run from just below `large` to just above it.
  large_map.FillTo(large - window * static_cast<uint64_t>(rounds) / 2);
  const double fill_s = std::chrono::duration<double>(Clock::now() - fill_start).count();
  // The large map's own memory: the baseline maps kept below would add to a later reading.
  const double peak_rss = placegraph::bench::ReadResidentMemory().peak_mib;
  std::vector<double> small_us, large_us;
  // Each round's small map is kept, so its window takes fresh memory from the system as the
  // growing large map's does. Reusing the memory of a freed small map made the baseline cheaper
  // than any growing map: on a virtual machine the first touch of memory the host has not backed
  // yet costs more than the segmenter's work (measured: --large 1000000 went from 4.9 to 9.8 us
  // per keyframe with the heap on transparent huge pages, all of it page zeroing).
  std::vector<std::unique_ptr<GrowingMap>> small_maps;
  for (int r = 0; r < rounds; ++r) {
    // The same floor from the start: the window is centred on `small`.
    GrowingMap& small_map = *small_maps.emplace_back(std::make_unique<GrowingMap>(keep_landmarks, patrol_rows));
    small_map.FillTo(small - window / 2);
    small_us.push_back(small_map.TimeNext(window));
    large_us.push_back(large_map.TimeNext(window));
  }
  size_t live = 0;
  for (const auto& [id, place] : large_map.segmenter->places()) live += place.merged_into == 0;
  const double small_median = placegraph::bench::Median(small_us), large_median = placegraph::bench::Median(large_us);
  std::printf("  per keyframe at %8llu keyframes: %8.2f us (baseline; rounds %.2f .. %.2f)\n",
              static_cast<unsigned long long>(small), small_median,
              *std::min_element(small_us.begin(), small_us.end()), *std::max_element(small_us.begin(), small_us.end()));
  std::printf("  per keyframe at %8llu keyframes: %8.2f us (rounds %.2f .. %.2f; %zu live places; filling took %.1f s)\n",
              static_cast<unsigned long long>(large), large_median,
              *std::min_element(large_us.begin(), large_us.end()), *std::max_element(large_us.begin(), large_us.end()),
              live, fill_s);
  const double ratio = large_median / small_median;
  std::printf("  ratio large / small = %.2f (target <= 1.5)\n", ratio);
  std::printf("  peak resident memory %.0f MiB once the large map is filled (landmark ids of keyframes no grid holds %s)\n", peak_rss,
              keep_landmarks ? "kept" : "released");
  std::printf("{\"benchmark\":\"mapping\",\"small_keyframes\":%llu,\"large_keyframes\":%llu,\"rounds\":%d,"
              "\"window\":%llu,\"small_us_per_keyframe\":%.3f,\"large_us_per_keyframe\":%.3f,\"ratio\":%.3f,"
              "\"target_ratio\":1.5,\"meets_target\":%s,\"live_places\":%zu,\"keep_landmarks\":%s,"
              "\"patrol_rows\":%d,\"peak_rss_mib\":%.0f}\n",
              static_cast<unsigned long long>(small), static_cast<unsigned long long>(large), rounds,
              static_cast<unsigned long long>(window), small_median, large_median, ratio,
              ratio <= 1.5 ? "true" : "false", live, keep_landmarks ? "true" : "false", patrol_rows, peak_rss);
  return 0;
}
