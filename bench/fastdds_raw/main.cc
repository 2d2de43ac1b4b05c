// placegraph-bench-fastdds-raw: Fast DDS's own throughput on this machine for the ingest
// benchmark's sample sizes, with no placegraph type, QoS or code in the way. N publisher
// participants (this process, one thread each) write M pairs of octet samples (a keyframe's and a
// detection set's size) as fast as Fast DDS takes them to one subscriber in a child process (this
// program again, --role subscriber); keyframes/s runs from the first write to the subscriber's
// last keyframe-sized sample (both processes read the same monotonic clock). Every setting of
// RawSettings is a flag; the defaults are the throughput-oriented ones. Runs inside the loopback
// profile (FASTRTPS_DEFAULT_PROFILES_FILE); the last line is one JSON object.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "bench/fastdds_raw/raw_participant.h"
#include "client/process/child_process.h"
#include "service/options/flags.h"

namespace {

using namespace placegraph;
using namespace placegraph::bench::fastdds_raw;
using Clock = std::chrono::steady_clock;

int64_t SteadyNs(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

void DefineFlags(options::Flags& flags) {
  const RawSettings d;
  flags.DefineInt("robots", d.robots, 1, 64, "N", "publisher participants");
  flags.DefineInt("keyframes", d.keyframes, 1, 1000000, "M", "sample pairs per publisher");
  flags.DefineInt("keyframe-bytes", d.keyframe_bytes, 0, 4 << 20, "B", "first sample's payload");
  flags.DefineInt("detection-bytes", d.detection_bytes, 0, 4 << 20, "B", "second sample's payload");
  flags.DefineInt("domain", 63, 0, 230, "N", "DDS domain");
  flags.DefineBool("keep-last", "KEEP_LAST --history instead of KEEP_ALL");
  flags.DefineInt("history", d.history, 1, 10000000, "N", "history bound / depth");
  flags.DefineInt("heartbeat-ms", d.heartbeat_ms, 1, 10000, "MS", "writers' heartbeat period");
  flags.DefineBool("async", "asynchronous publish mode");
  flags.DefineInt("socket-buffer", d.socket_buffer_bytes, 0, 1 << 30, "B",
                  "UDP send/receive buffer (0: system default)");
  flags.DefineBool("shm", "add the shared-memory transport (same host)");
  flags.DefineInt("flow-bytes", d.flow_bytes_per_10ms, 0, INT32_MAX, "B",
                  "with --async: a flow controller sending at most B bytes per 10 ms per "
                  "publisher (0: none)");
  flags.DefineChoice("role", "bench", {"bench", "subscriber"}, "internal: the subscriber child");
  flags.DefineInt("expect", 0, 0, INT64_MAX, "N", "internal: keyframe samples to wait for");
  flags.DefineBool("help", "print this help");
}

RawSettings SettingsOf(const options::Flags& flags) {
  RawSettings s;
  s.robots = static_cast<int>(flags.GetInt("robots"));
  s.keyframes = static_cast<int>(flags.GetInt("keyframes"));
  s.keyframe_bytes = static_cast<int>(flags.GetInt("keyframe-bytes"));
  s.detection_bytes = static_cast<int>(flags.GetInt("detection-bytes"));
  s.domain_id = static_cast<int>(flags.GetInt("domain"));
  s.keep_all = !flags.GetBool("keep-last");
  s.history = static_cast<int>(flags.GetInt("history"));
  s.heartbeat_ms = static_cast<int>(flags.GetInt("heartbeat-ms"));
  s.asynchronous = flags.GetBool("async");
  s.socket_buffer_bytes = static_cast<int>(flags.GetInt("socket-buffer"));
  s.shared_memory = flags.GetBool("shm");
  s.flow_bytes_per_10ms = static_cast<int>(flags.GetInt("flow-bytes"));
  return s;
}

// Prints "received N last_steady_ns T" once `expected` keyframe samples arrived (0), or after 120 s (1).
int RunSubscriber(const RawSettings& settings, size_t expected) {
  auto participant = RawParticipant::Create(settings, "bench-fastdds-raw-subscriber");
  if (!participant.ok()) {
    std::fprintf(stderr, "%s\n", participant.status().ToString().c_str());
    return 1;
  }
  std::mutex mutex;
  std::condition_variable done;
  size_t received = 0;
  Clock::time_point last;
  Status s = (*participant)->CreateReaders([&](int topic) {
    if (topic != 0) return;
    std::lock_guard<std::mutex> lock(mutex);
    last = Clock::now();
    if (++received == expected) done.notify_all();
  });
  if (!s.ok()) {
    std::fprintf(stderr, "%s\n", s.ToString().c_str());
    return 1;
  }
  std::unique_lock<std::mutex> lock(mutex);
  const bool all = done.wait_for(lock, std::chrono::seconds(120), [&] { return received == expected; });
  std::printf("received %zu last_steady_ns %lld\n", received, static_cast<long long>(SteadyNs(last)));
  std::fflush(stdout);
  lock.unlock();
  participant->reset();
  return all ? 0 : 1;
}

std::vector<std::string> ChildArgs(const std::string& self, const options::Flags& flags, size_t expected) {
  std::vector<std::string> args = {self, "--role", "subscriber", "--expect", std::to_string(expected)};
  for (const char* name : {"keyframe-bytes", "detection-bytes", "domain", "history", "heartbeat-ms",
                           "socket-buffer"}) {
    args.push_back(std::string("--") + name);
    args.push_back(std::to_string(flags.GetInt(name)));
  }
  for (const char* name : {"keep-last", "shm"}) {
    if (flags.GetBool(name)) args.push_back(std::string("--") + name);
  }
  return args;
}

int Fail(const std::string& what) {
  std::fprintf(stderr, "placegraph-bench-fastdds-raw: %s\n", what.c_str());
  return 1;
}

int RunBench(const RawSettings& settings, const options::Flags& flags, const std::string& self) {
  const size_t expected = static_cast<size_t>(settings.robots) * settings.keyframes;
  char pattern[] = "/tmp/placegraph-fastdds-raw-XXXXXX";
  const std::string work = mkdtemp(pattern);
  process::ChildProcess child(ChildArgs(self, flags, expected), work + "/subscriber");
  std::vector<std::unique_ptr<RawParticipant>> publishers;
  for (int i = 0; i < settings.robots; ++i) {
    auto p = RawParticipant::Create(settings, "bench-fastdds-raw-" + std::to_string(i + 1));
    if (!p.ok()) return Fail(p.status().ToString());
    if (Status s = (*p)->CreateWriters(); !s.ok()) return Fail(s.ToString());
    publishers.push_back(std::move(p).value());
  }
  const auto match_deadline = Clock::now() + std::chrono::seconds(20);
  for (auto& p : publishers) {
    while (p->MatchedReaders(0) < 1 || p->MatchedReaders(1) < 1) {
      if (!child.Running()) return Fail("subscriber exited: " + child.Stderr());
      if (Clock::now() > match_deadline) return Fail("no match with the subscriber");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  const auto start = Clock::now();
  std::atomic<bool> failed{false};
  std::string failure;
  std::mutex failure_mutex;
  std::vector<std::thread> threads;
  for (int i = 0; i < settings.robots; ++i) {
    threads.emplace_back([&, i] {
      Octets keyframe{static_cast<uint32_t>(i), 0, std::vector<uint8_t>(settings.keyframe_bytes, 7)};
      Octets detections{static_cast<uint32_t>(i), 0, std::vector<uint8_t>(settings.detection_bytes, 9)};
      for (int k = 0; k < settings.keyframes && !failed; ++k) {
        keyframe.sequence = detections.sequence = static_cast<uint32_t>(k);
        Status s = publishers[i]->Write(0, keyframe);
        if (s.ok()) s = publishers[i]->Write(1, detections);
        if (!s.ok()) {
          std::lock_guard<std::mutex> lock(failure_mutex);
          failure = s.message();
          failed = true;
        }
      }
    });
  }
  for (auto& t : threads) t.join();
  const double write_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (failed) return Fail("a write failed: " + failure);
  const std::optional<int> exit_code = child.Wait(std::chrono::seconds(130));
  std::istringstream report(child.Stdout());
  std::string word;
  size_t received = 0;
  long long last_ns = 0;
  report >> word >> received >> word >> last_ns;
  publishers.clear();
  std::error_code ec;
  std::filesystem::remove_all(work, ec);
  if (exit_code != 0 || received != expected) {
    return Fail("the subscriber received " + std::to_string(received) + " of " + std::to_string(expected));
  }
  const double seconds = static_cast<double>(last_ns - SteadyNs(start)) / 1e9;
  const double keyframes_per_s = static_cast<double>(expected) / seconds;
  std::printf("Fast DDS raw: %d publishers x %d pairs (%d + %d bytes): %.0f keyframes/s, %.0f "
              "samples/s (writes took %.3f s of %.3f s)\n",
              settings.robots, settings.keyframes, settings.keyframe_bytes, settings.detection_bytes,
              keyframes_per_s, 2 * keyframes_per_s, write_seconds, seconds);
  std::printf(
      "{\"benchmark\":\"fastdds_raw\",\"robots\":%d,\"keyframes_per_robot\":%d,\"keyframe_bytes\":%d,"
      "\"detection_bytes\":%d,\"keep_all\":%s,\"heartbeat_ms\":%d,\"asynchronous\":%s,"
      "\"socket_buffer_bytes\":%d,\"shared_memory\":%s,\"flow_bytes_per_10ms\":%d,"
      "\"keyframes_per_s\":%.0f}\n",
      settings.robots, settings.keyframes, settings.keyframe_bytes, settings.detection_bytes,
      settings.keep_all ? "true" : "false", settings.heartbeat_ms,
      settings.asynchronous ? "true" : "false", settings.socket_buffer_bytes,
      settings.shared_memory ? "true" : "false", settings.flow_bytes_per_10ms, keyframes_per_s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  options::Flags flags;
  DefineFlags(flags);
  if (Status s = flags.Parse(std::vector<std::string>(argv + 1, argv + argc)); !s.ok()) {
    std::fprintf(stderr, "%s\n%s", s.message().c_str(), flags.Describe().c_str());
    return 2;
  }
  if (flags.GetBool("help")) {
    std::printf("usage: placegraph-bench-fastdds-raw [flags]\n%s", flags.Describe().c_str());
    return 0;
  }
  const RawSettings settings = SettingsOf(flags);
  if (Status s = settings.Validate(); !s.ok()) return Fail(s.message());
  if (flags.GetString("role") == "subscriber") {
    return RunSubscriber(settings, static_cast<size_t>(flags.GetInt("expect")));
  }
  std::error_code ec;
  const auto self = std::filesystem::canonical("/proc/self/exe", ec);
  return RunBench(settings, flags, ec ? std::string(argv[0]) : self.string());
}
