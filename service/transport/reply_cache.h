// The last few replies a server wrote, keyed by the request's client id and sequence number, so a
// re-sent request is answered again without running the handler twice. DdsTransport keeps one per
// served service and uses it from that service's request callback only, which the vendor adapters
// run one request at a time (no lock).
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_REPLY_CACHE_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_REPLY_CACHE_H_

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <utility>

namespace placegraph::transport {

// What RequestHeader carries and ReplyHeader echoes.
struct Correlation {
  std::string client_id;         // at most 64 characters
  uint64_t sequence_number = 0;  // per client, increasing
};

template <typename Reply>
class ReplyCache {
 public:
  // Callers re-send every 200 ms while a handler runs, so the duplicates of one slow request sit
  // right behind it; a handful of entries catches them. Replies may be ~1 MB: keep it small.
  static constexpr size_t kCapacity = 8;

  // The reply already written for `correlation`, or nullptr.
  const Reply* Find(const Correlation& correlation) const {
    for (const auto& [key, reply] : entries_) {
      if (key.sequence_number == correlation.sequence_number &&
          key.client_id == correlation.client_id) {
        return &reply;
      }
    }
    return nullptr;
  }

  // Remembers `reply` for `correlation`, forgetting the oldest entry beyond kCapacity.
  void Insert(Correlation correlation, Reply reply) {
    entries_.emplace_back(std::move(correlation), std::move(reply));
    if (entries_.size() > kCapacity) entries_.pop_front();
  }

 private:
  std::deque<std::pair<Correlation, Reply>> entries_;  // oldest first
};

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_REPLY_CACHE_H_
