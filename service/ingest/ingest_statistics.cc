#include "service/ingest/ingest_statistics.h"

#include <algorithm>

namespace placegraph::ingest {
namespace {
constexpr int64_t kNsPerSecond = 1'000'000'000;
}  // namespace

IngestStatistics::RobotCounters& IngestStatistics::CountersLocked(const std::string& map_id,
                                                                  const std::string& robot_id) {
  auto key = std::make_pair(map_id, robot_id);
  if (auto it = robots_.find(key); it != robots_.end()) return it->second;
  if (robots_.size() >= kMaxTrackedRobots) {
    // Scans every pair, but only when a new one arrives at the bound.
    auto evicted = robots_.end();
    for (auto it = robots_.begin(); it != robots_.end(); ++it) {
      const bool never_accepted = it->second.accepted == 0;
      if (evicted == robots_.end()) {
        evicted = it;
        continue;
      }
      const bool evicted_never_accepted = evicted->second.accepted == 0;
      if (never_accepted != evicted_never_accepted) {
        if (never_accepted) evicted = it;
      } else if (it->second.last_seen_ns < evicted->second.last_seen_ns) {
        evicted = it;
      }
    }
    robots_.erase(evicted);
  }
  return robots_[std::move(key)];
}

void IngestStatistics::RecordAccepted(const std::string& map_id, const std::string& robot_id,
                                      int64_t now_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  RobotCounters& c = CountersLocked(map_id, robot_id);
  ++c.accepted;
  ++keyframes_total_;
  c.last_seen_ns = now_ns;
  const int64_t second = now_ns / kNsPerSecond;
  auto& slot = c.per_second[static_cast<size_t>(second % kRateWindowSeconds)];
  if (slot.first != second) slot = {second, 0};
  ++slot.second;
}

void IngestStatistics::RecordRejected(const std::string& map_id, const std::string& robot_id,
                                      core::RejectReason reason, int64_t now_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  RobotCounters& c = CountersLocked(map_id, robot_id);
  ++c.rejected;
  ++rejects_total_;
  c.last_seen_ns = now_ns;
  ++c.by_reason[static_cast<size_t>(reason)];
}

void IngestStatistics::RecordUndecodable(const core::UndecodableSample& sample, int64_t now_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++undecodable_total_;
  auto it = writers_.find(sample.writer);
  if (it == writers_.end()) {
    if (writers_.size() >= kMaxTrackedWriters) {
      auto oldest = writers_.begin();
      for (auto w = writers_.begin(); w != writers_.end(); ++w) {
        if (w->second.last_seen_ns < oldest->second.last_seen_ns) oldest = w;
      }
      writers_.erase(oldest);
    }
    it = writers_.emplace(sample.writer, WriterCounters{}).first;
    it->second.count.writer = sample.writer;
  }
  core::UndecodableCount& c = it->second.count;
  c.kind = sample.kind;
  if (!sample.robot_id.empty()) {
    c.map_id = sample.map_id;
    c.robot_id = sample.robot_id;
  }
  ++c.count;
  it->second.last_seen_ns = now_ns;
}

IngestStatistics::Snapshot IngestStatistics::TakeSnapshot(int64_t now_ns) const {
  std::lock_guard<std::mutex> lock(mutex_);
  Snapshot s;
  s.undecodable_total = undecodable_total_;
  std::vector<const WriterCounters*> writers;
  for (const auto& [guid, w] : writers_) writers.push_back(&w);
  std::sort(writers.begin(), writers.end(),
            [](const WriterCounters* a, const WriterCounters* b) { return a->last_seen_ns > b->last_seen_ns; });
  for (const WriterCounters* w : writers) s.undecodable.push_back(w->count);
  s.keyframes_total = keyframes_total_;
  s.rejects_total = rejects_total_;
  const int64_t now_s = now_ns / kNsPerSecond;
  for (const auto& [key, c] : robots_) {
    core::RobotStatus r;
    r.map_id = key.first;
    r.robot_id = key.second;
    r.rejects = c.rejected;
    r.last_seen_ns = c.last_seen_ns;
    uint64_t recent = 0;
    for (const auto& [second, count] : c.per_second) {
      if (second > now_s - kRateWindowSeconds && second <= now_s) recent += count;
    }
    r.ingest_rate_hz = static_cast<double>(recent) / kRateWindowSeconds;
    s.robots.push_back(std::move(r));
    for (size_t i = 0; i < c.by_reason.size(); ++i) {
      if (c.by_reason[i] == 0) continue;
      s.reject_counts.push_back({key.second, static_cast<core::RejectReason>(i), c.by_reason[i]});
    }
  }
  return s;
}

}  // namespace placegraph::ingest
