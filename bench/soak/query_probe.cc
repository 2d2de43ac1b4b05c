#include "bench/soak/query_probe.h"

namespace placegraph::bench {

QueryProbe::QueryProbe(Client* client, QueryProbeOptions options) : client_(client), options_(std::move(options)) {}

QueryProbe::~QueryProbe() { Stop(); }

void QueryProbe::Start() {
  if (!thread_.joinable()) thread_ = std::thread([this] { Run(); });
}

void QueryProbe::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

std::vector<double> QueryProbe::TakeRoundTrips() {
  std::lock_guard lock(mutex_);
  return std::exchange(round_trips_us_, {});
}

void QueryProbe::Run() {
  core::MapQueryRequest request;
  request.kind = options_.kind;
  request.map_id = options_.map_id;
  while (!stop_) {
    const auto start = std::chrono::steady_clock::now();
    const bool ok = client_->MapQuery(request).ok();
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    if (ok) {
      std::lock_guard lock(mutex_);
      round_trips_us_.push_back(us);
    } else {
      ++failures_;
    }
    std::this_thread::sleep_for(options_.pause);
  }
}

}  // namespace placegraph::bench
