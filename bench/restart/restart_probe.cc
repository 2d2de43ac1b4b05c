#include "bench/restart/restart_probe.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <malloc.h>
#include <memory>

#include "bench/common/process_memory.h"
#include "client/process/child_process.h"
#include "service/ingest/mapping_worker.h"
#include "service/mapping/place_segmenter_factory.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/create_sqlite_map_store.h"

namespace placegraph::bench {
namespace {

// The one line between child and parent (also readable by a person).
constexpr const char* kFigures =
    "restart keyframes=%llu wall_s=%lf cpu_s=%lf opened_rss_mib=%lf peak_rss_mib=%lf rss_mib=%lf";

double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) / 1e9;
}

Result<RestartFigures> Restart(const std::string& path, const std::string& map_id) {
  storage::MapStoreOptions options;
  options.path = path;
  auto opened = storage::CreateSqliteMapStore(options);
  if (!opened.ok()) return opened.status();
  std::unique_ptr<storage::MapStoreInterface> store = std::move(opened).value();
  RestartFigures figures;
  auto maps = store->ListMaps();
  if (!maps.ok()) return maps.status();
  for (const core::MapInfo& m : *maps) {
    if (m.map_id == map_id) figures.keyframes = m.keyframes;
  }
  figures.opened_rss_mib = ReadResidentMemory().now_mib;
  ingest::MappingWorker worker(map_id, mapping::CreatePlaceSegmenter(mapping::PlaceSegmenterOptions{}), store.get(),
                               [](core::MapEvent) {});
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = ProcessCpuSeconds();
  if (Status s = worker.Rebuild(); !s.ok()) return s;
  figures.cpu_s = ProcessCpuSeconds() - cpu_start;
  figures.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  // The heap hands freed memory back only when asked: settled is then what the worker keeps.
  malloc_trim(0);
  const ResidentMemory memory = ReadResidentMemory();
  figures.peak_rss_mib = memory.peak_mib;
  figures.rss_mib = memory.now_mib;
  if (Status s = store->Close(); !s.ok()) return s;
  return figures;
}

}  // namespace

int RunRebuildOnly(const std::string& path, const std::string& map_id) {
  Result<RestartFigures> f = Restart(path, map_id);
  if (!f.ok()) {
    std::fprintf(stderr, "restart of %s failed: %s\n", path.c_str(), f.status().ToString().c_str());
    return 1;
  }
  std::printf(kFigures, static_cast<unsigned long long>(f->keyframes), f->wall_s, f->cpu_s, f->opened_rss_mib,
              f->peak_rss_mib, f->rss_mib);
  std::printf("\n");
  return 0;
}

Result<RestartFigures> RestartInChild(const std::string& self, const std::string& path, const std::string& map_id,
                                      const std::string& log_prefix) {
  const process::RunResult run =
      process::Run({self, "--rebuild-only", path, map_id}, log_prefix, std::chrono::hours(1));
  RestartFigures f;
  unsigned long long keyframes = 0;
  if (run.exit_code != 0 || std::sscanf(run.out.c_str(), kFigures, &keyframes, &f.wall_s, &f.cpu_s, &f.opened_rss_mib,
                                        &f.peak_rss_mib, &f.rss_mib) != 6) {
    return Internal("restart process exited " + std::to_string(run.exit_code) + ": " + run.err);
  }
  f.keyframes = keyframes;
  return f;
}

}  // namespace placegraph::bench
