// The last few replies a server wrote, keyed by the request's client id and sequence number, so a
// re-sent request is answered again without running the handler twice. FastDdsTransport::Serve
// keeps one per service and uses it from that service's reader callback only (no lock).
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_REPLY_CACHE_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_REPLY_CACHE_H_

#include <cstddef>
#include <deque>
#include <utility>

#include "service/transport/fastdds/conversions.h"

namespace placegraph::transport::fastdds {

template <typename WireReply>
class ReplyCache {
 public:
  // Callers re-send every 200 ms while a handler runs, so the duplicates of one slow request sit
  // right behind it; a handful of entries catches them. Replies may be ~1 MB: keep it small.
  static constexpr size_t kCapacity = 8;

  // The reply already written for `correlation`, or nullptr.
  WireReply* Find(const Correlation& correlation) {
    for (auto& [key, reply] : entries_) {
      if (key.sequence_number == correlation.sequence_number &&
          key.client_id == correlation.client_id) {
        return &reply;
      }
    }
    return nullptr;
  }

  // Remembers `reply` for `correlation`, forgetting the oldest entry beyond kCapacity.
  void Insert(Correlation correlation, WireReply reply) {
    entries_.emplace_back(std::move(correlation), std::move(reply));
    if (entries_.size() > kCapacity) entries_.pop_front();
  }

 private:
  std::deque<std::pair<Correlation, WireReply>> entries_;  // oldest first
};

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_REPLY_CACHE_H_
