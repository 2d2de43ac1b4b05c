// placegraph-bench-restart: what a restart of placegraphd costs on a map kept for months. For two
// map sizes it builds a map file as the daemon does (real ingest pipeline, SQLite store, mapping
// worker), then restarts on it in a child process of its own (MappingWorker::Rebuild, which
// replays the mapping log) and reads its time and its peak and settled resident memory. The
// figures are ratios: per-keyframe rebuild time large / small (target: it does not grow) and the
// large map's peak / settled memory (what loading costs beyond what the mapper keeps). The last
// line is one JSON object.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "bench/common/flag_exit.h"
#include "bench/common/median.h"
#include "bench/restart/restart_probe.h"
#include "bench/restart/stored_map.h"
#include "client/process/child_process.h"
#include "service/options/flags.h"
#include "service/core/log.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/create_sqlite_map_store.h"

namespace {

using namespace placegraph;

// What a client sees of the place layer: each place's id, merge target, keyframes and category.
using PlaceLayer = std::vector<std::tuple<uint64_t, uint64_t, uint32_t, std::string>>;

Result<PlaceLayer> ReadPlaceLayer(const std::string& path, const std::string& map_id) {
  storage::MapStoreOptions options;
  options.path = path;
  options.read_only = true;
  auto store = storage::CreateSqliteMapStore(options);
  if (!store.ok()) return store.status();
  auto places = (*store)->ListPlaces(map_id);
  if (!places.ok()) return places.status();
  PlaceLayer layer;
  for (const core::PlaceInfo& p : *places) layer.emplace_back(p.place_id, p.merged_into_id, p.keyframes, p.category);
  return layer;
}

struct SizeFigures {
  bench::StoredMapFigures built;
  bench::RestartFigures restart;  // medians over the restarts (peak: the highest)
  size_t live_places = 0;
  bool layer_kept = false;  // the place layer after each restart equals the one before
  double wall_us() const { return restart.wall_s * 1e6 / static_cast<double>(restart.keyframes); }
  double cpu_us() const { return restart.cpu_s * 1e6 / static_cast<double>(restart.keyframes); }
};

Result<SizeFigures> MeasureSize(const std::string& self, const std::string& dir, bench::StoredMapOptions options,
                                int restarts) {
  const std::string path = dir + "/map-" + std::to_string(options.keyframes) + ".db";
  const std::string& map_id = options.floor.map_id;
  SizeFigures figures;
  auto built = bench::BuildStoredMap(path, options);
  if (!built.ok()) return built.status();
  figures.built = *built;
  auto before = ReadPlaceLayer(path, map_id);
  if (!before.ok()) return before.status();
  for (const auto& place : *before) figures.live_places += std::get<1>(place) == 0;
  figures.layer_kept = true;
  std::vector<double> wall, cpu, opened, settled;
  for (int r = 0; r < restarts; ++r) {
    auto restart = bench::RestartInChild(self, path, map_id, path + ".restart-" + std::to_string(r));
    if (!restart.ok()) return restart.status();
    figures.restart.keyframes = restart->keyframes;
    wall.push_back(restart->wall_s);
    cpu.push_back(restart->cpu_s);
    opened.push_back(restart->opened_rss_mib);
    settled.push_back(restart->rss_mib);
    figures.restart.peak_rss_mib = std::max(figures.restart.peak_rss_mib, restart->peak_rss_mib);
    auto after = ReadPlaceLayer(path, map_id);
    if (!after.ok()) return after.status();
    figures.layer_kept = figures.layer_kept && *after == *before;
  }
  figures.restart.wall_s = bench::Median(wall);
  figures.restart.cpu_s = bench::Median(cpu);
  figures.restart.opened_rss_mib = bench::Median(opened);
  figures.restart.rss_mib = bench::Median(settled);
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);  // GBs at large sizes
  return figures;
}

void PrintSize(const SizeFigures& f) {
  std::printf("  %8llu keyframes (built in %.1f s, %zu live places%s): rebuild %.2f s wall, %.2f s CPU = %.1f us "
              "per keyframe (CPU %.1f); peak RSS %.0f MiB, after rebuild %.0f MiB (store open: %.0f MiB)\n",
              static_cast<unsigned long long>(f.restart.keyframes), f.built.seconds, f.live_places,
              f.layer_kept ? ", the same after restart" : ", CHANGED by the restart", f.restart.wall_s, f.restart.cpu_s,
              f.wall_us(), f.cpu_us(), f.restart.peak_rss_mib, f.restart.rss_mib, f.restart.opened_rss_mib);
}

void PrintJsonFields(const char* size, const SizeFigures& f) {
  std::printf("\"%s_keyframes\":%llu,\"%s_build_s\":%.2f,\"%s_live_places\":%zu,\"%s_layer_kept\":%s,"
              "\"%s_rebuild_wall_s\":%.3f,\"%s_rebuild_cpu_s\":%.3f,\"%s_wall_us_per_keyframe\":%.2f,"
              "\"%s_cpu_us_per_keyframe\":%.2f,\"%s_opened_rss_mib\":%.1f,\"%s_peak_rss_mib\":%.1f,"
              "\"%s_rss_mib\":%.1f,",
              size, static_cast<unsigned long long>(f.restart.keyframes), size, f.built.seconds, size, f.live_places,
              size, f.layer_kept ? "true" : "false", size, f.restart.wall_s, size, f.restart.cpu_s, size, f.wall_us(),
              size, f.cpu_us(), size, f.restart.opened_rss_mib, size, f.restart.peak_rss_mib, size, f.restart.rss_mib);
}

}  // namespace

int main(int argc, char** argv) {
  // The hidden mode the benchmark runs itself in: one measured restart.
  if (argc == 4 && std::string(argv[1]) == "--rebuild-only") return bench::RunRebuildOnly(argv[2], argv[3]);
  options::Flags flags;
  flags.DefineInt("small", 20000, 100, 100000000, "N", "keyframes in the baseline map");
  flags.DefineInt("large", 200000, 1000, 100000000, "N", "keyframes in the measured map (at least 10x --small)");
  flags.DefineInt("robots", 3, 1, 100, "N", "robots sweeping the floor");
  flags.DefineInt("patrol-rows", 6, 1, 1000000, "N", "rows of rooms the robots sweep again and again");
  flags.DefineInt("rooms-per-row", 40, 1, 100000, "N", "6 m rooms in each row");
  flags.DefineInt("restarts", 1, 1, 100, "N", "restarts of each map; times are their median, the peak their highest");
  flags.DefineBool("help", "print this help");
  if (auto code = bench::ParseFlagsOrExit(flags, argc, argv, "placegraph-bench-restart")) return *code;
  const uint64_t small = static_cast<uint64_t>(flags.GetInt("small"));
  const uint64_t large = static_cast<uint64_t>(flags.GetInt("large"));
  if (large < 10 * small) {
    std::fprintf(stderr, "need --large >= 10 x --small\n");
    return 2;
  }
  SetLogLevel(LogLevel::kWarning);  // the worker's "rebuilt ..." lines would interleave with the figures
  bench::StoredMapOptions options;
  options.floor.robots = static_cast<int>(flags.GetInt("robots"));
  options.floor.rows = static_cast<int>(flags.GetInt("patrol-rows"));
  options.floor.rooms_per_row = static_cast<int>(flags.GetInt("rooms-per-row"));
  const int restarts = static_cast<int>(flags.GetInt("restarts"));
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string dir = process::MakeTempDir("placegraph-bench-restart");
  if (dir.empty()) {
    std::fprintf(stderr, "cannot make a temporary folder\n");
    return 1;
  }
  std::printf("restart benchmark: %d robots patrolling %d rows of %d rooms, a %d-beam scan per keyframe, "
              "default 360ST segmenter, %d restart(s) per map\n",
              options.floor.robots, options.floor.rows, options.floor.rooms_per_row, options.scan.beams, restarts);
  std::vector<SizeFigures> sizes;
  for (uint64_t keyframes : {small, large}) {
    options.keyframes = keyframes;
    auto figures = MeasureSize(self, dir, options, restarts);
    if (!figures.ok()) {
      std::fprintf(stderr, "%s\n", figures.status().ToString().c_str());
      process::RemoveTree(dir);
      return 1;
    }
    PrintSize(*figures);
    sizes.push_back(*figures);
  }
  process::RemoveTree(dir);
  const SizeFigures &s = sizes[0], &l = sizes[1];
  const double cpu_ratio = l.cpu_us() / s.cpu_us(), wall_ratio = l.wall_us() / s.wall_us();
  const double transient = l.restart.peak_rss_mib / l.restart.rss_mib;
  std::printf("  per-keyframe rebuild time large / small = %.2f CPU, %.2f wall (target <= 1.5: it does not grow)\n",
              cpu_ratio, wall_ratio);
  std::printf("  peak / settled RSS of the large map = %.2f (what loading holds beyond what the mapper keeps)\n",
              transient);
  std::printf("{\"benchmark\":\"restart\",\"robots\":%d,\"patrol_rows\":%d,\"rooms_per_row\":%d,\"scan_beams\":%d,"
              "\"restarts\":%d,",
              options.floor.robots, options.floor.rows, options.floor.rooms_per_row, options.scan.beams, restarts);
  PrintJsonFields("small", s);
  PrintJsonFields("large", l);
  const bool kept = s.layer_kept && l.layer_kept;
  std::printf("\"cpu_us_ratio\":%.3f,\"wall_us_ratio\":%.3f,\"target_ratio\":1.5,\"meets_target\":%s,"
              "\"large_peak_over_settled_rss\":%.3f,\"layer_kept\":%s}\n",
              cpu_ratio, wall_ratio, cpu_ratio <= 1.5 ? "true" : "false", transient, kept ? "true" : "false");
  return kept ? 0 : 1;
}
