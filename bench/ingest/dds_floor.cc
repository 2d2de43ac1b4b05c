#include "bench/ingest/dds_floor.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <thread>

#include "bench/ingest/vendor_name.h"
#include "client/process/child_process.h"

namespace placegraph::bench {
namespace {

using Clock = std::chrono::steady_clock;

int64_t SteadyNs(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

}  // namespace

int RunFloorSubscriber(transport::Vendor vendor, int domain_id, size_t expected) {
  transport::TransportOptions options;
  options.domain_id = domain_id;
  options.participant_name = "bench-dds-floor-subscriber";
  auto subscriber = transport::CreateTransport(vendor, options);
  if (!subscriber.ok()) {
    std::fprintf(stderr, "floor subscriber: %s\n", subscriber.status().ToString().c_str());
    return 1;
  }
  std::mutex mutex;
  std::condition_variable done;
  size_t received = 0;
  Clock::time_point last;
  Status s = (*subscriber)->Subscribe(transport::Topic::kKeyframes, [&](transport::TopicMessage) {
    std::lock_guard<std::mutex> lock(mutex);
    last = Clock::now();
    if (++received == expected) done.notify_all();
  });
  // Detections travel too, as in the end-to-end run, and are received but not counted.
  if (s.ok()) s = (*subscriber)->Subscribe(transport::Topic::kDetections, [](transport::TopicMessage) {});
  if (!s.ok()) {
    std::fprintf(stderr, "floor subscriber: %s\n", s.ToString().c_str());
    return 1;
  }
  std::unique_lock<std::mutex> lock(mutex);
  const bool all = done.wait_for(lock, std::chrono::seconds(120), [&] { return received == expected; });
  std::printf("received %zu last_steady_ns %lld\n", received, static_cast<long long>(SteadyNs(last)));
  std::fflush(stdout);
  lock.unlock();
  subscriber->reset();
  return all ? 0 : 1;
}

Result<double> MeasureDdsFloor(const std::vector<RobotSamples>& samples,
                               const ChildRoleOptions& options) {
  size_t expected = 0;
  for (const auto& r : samples) expected += r.keyframes.size();
  process::ChildProcess child(
      {options.self_path, "--role", "floor-subscriber", "--dds", VendorName(options.vendor),
       "--domain", std::to_string(options.domain_id), "--expect", std::to_string(expected)},
      options.work_dir + "/floor-subscriber-" + VendorName(options.vendor));

  transport::TransportOptions transport_options;
  transport_options.domain_id = options.domain_id;
  std::vector<std::unique_ptr<transport::TransportInterface>> publishers;
  for (size_t i = 0; i < samples.size(); ++i) {
    transport_options.participant_name = "bench-dds-floor-robot-" + std::to_string(i + 1);
    auto p = transport::CreateTransport(options.vendor, transport_options);
    if (!p.ok()) return p.status();
    for (auto t : {transport::Topic::kKeyframes, transport::Topic::kDetections}) {
      if (Status a = (*p)->Advertise(t); !a.ok()) return a;
    }
    publishers.push_back(std::move(p).value());
  }
  // Publish only once every publisher sees the subscriber, as robots do in steady state.
  const auto match_deadline = Clock::now() + std::chrono::seconds(20);
  for (auto& p : publishers) {
    while (p->MatchedReaders(transport::Topic::kKeyframes) < 1 ||
           p->MatchedReaders(transport::Topic::kDetections) < 1) {
      if (!child.Running()) return Unavailable("DDS floor subscriber exited: " + child.Stderr());
      if (Clock::now() > match_deadline) return Timeout("DDS floor: no match");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  const auto start = Clock::now();
  std::vector<std::thread> threads;
  std::atomic<bool> failed{false};
  for (size_t i = 0; i < samples.size(); ++i) {
    threads.emplace_back([&, i] {
      for (size_t k = 0; k < samples[i].keyframes.size(); ++k) {
        if (!publishers[i]->Publish(samples[i].keyframes[k]).ok()) failed = true;
        if (!publishers[i]->Publish(samples[i].detections[k]).ok()) failed = true;
      }
    });
  }
  for (auto& t : threads) t.join();
  if (failed) return Unavailable("DDS floor: a publish failed");
  const std::optional<int> exit_code = child.Wait(std::chrono::seconds(130));
  std::istringstream report(child.Stdout());
  std::string word;
  size_t received = 0;
  long long last_ns = 0;
  report >> word >> received >> word >> last_ns;
  publishers.clear();
  if (exit_code != 0 || received != expected) {
    return Timeout("DDS floor: the subscriber received " + std::to_string(received) + " of " +
                   std::to_string(expected));
  }
  return static_cast<double>(expected) / (static_cast<double>(last_ns - SteadyNs(start)) / 1e9);
}

}  // namespace placegraph::bench
