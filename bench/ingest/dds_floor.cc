#include "bench/ingest/dds_floor.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace placegraph::bench {

Result<double> MeasureDdsFloor(const std::vector<RobotSamples>& samples, transport::Vendor vendor,
                               int domain_id) {
  transport::TransportOptions options;
  options.domain_id = domain_id;
  options.participant_name = "bench-dds-floor-subscriber";
  auto subscriber = transport::CreateTransport(vendor, options);
  if (!subscriber.ok()) return subscriber.status();

  size_t expected = 0;
  for (const auto& r : samples) expected += r.keyframes.size();
  std::mutex mutex;
  std::condition_variable done;
  size_t received = 0;
  Status s = (*subscriber)->Subscribe(transport::Topic::kKeyframes, [&](transport::TopicMessage) {
    std::lock_guard<std::mutex> lock(mutex);
    if (++received == expected) done.notify_all();
  });
  if (!s.ok()) return s;
  // Detections travel too, as in the end-to-end run, and are received but not counted.
  s = (*subscriber)->Subscribe(transport::Topic::kDetections, [](transport::TopicMessage) {});
  if (!s.ok()) return s;

  std::vector<std::unique_ptr<transport::TransportInterface>> publishers;
  for (size_t i = 0; i < samples.size(); ++i) {
    options.participant_name = "bench-dds-floor-robot-" + std::to_string(i + 1);
    auto p = transport::CreateTransport(vendor, options);
    if (!p.ok()) return p.status();
    for (auto t : {transport::Topic::kKeyframes, transport::Topic::kDetections}) {
      if (Status a = (*p)->Advertise(t); !a.ok()) return a;
    }
    publishers.push_back(std::move(p).value());
  }
  // Publish only once every publisher sees the subscriber, as robots do in steady state.
  const auto match_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (auto& p : publishers) {
    while (p->MatchedReaders(transport::Topic::kKeyframes) < 1 ||
           p->MatchedReaders(transport::Topic::kDetections) < 1) {
      if (std::chrono::steady_clock::now() > match_deadline) return Timeout("DDS floor: no match");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  const auto start = std::chrono::steady_clock::now();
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
  std::unique_lock<std::mutex> lock(mutex);
  if (!done.wait_for(lock, std::chrono::seconds(120), [&] { return received == expected; })) {
    return Timeout("DDS floor: received " + std::to_string(received) + " of " +
                   std::to_string(expected));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  lock.unlock();
  publishers.clear();
  subscriber->reset();
  return static_cast<double>(expected) / seconds;
}

}  // namespace placegraph::bench
