// Compile-time dispatch from a Topic, a Service or a wire type index to its core message types,
// for DdsTransport and the vendor adapters that build one typed endpoint per wire type.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_MESSAGE_DISPATCH_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_MESSAGE_DISPATCH_H_

#include <cassert>
#include <cstddef>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

#include "service/transport/transport_interface.h"

namespace placegraph::transport {
namespace internal {

template <typename Variant, typename F, size_t... I>
auto ForAlternative(size_t index, F&& f, std::index_sequence<I...>) {
  using Result = decltype(f(std::type_identity<std::variant_alternative_t<0, Variant>>{}));
  std::optional<Result> result;
  ((index == I ? (result.emplace(f(std::type_identity<std::variant_alternative_t<I, Variant>>{})),
                  true)
               : false) ||
   ...);
  assert(result.has_value() && "index outside the variant");
  return std::move(*result);
}

template <typename T, typename Variant>
struct IndexIn;

template <typename T, typename... Ts>
struct IndexIn<T, std::variant<Ts...>> {
  static constexpr size_t value = [] {
    size_t index = 0;
    ((std::is_same_v<T, Ts> ? false : (++index, true)) && ...);
    return index;
  }();
};

}  // namespace internal

// Every type on the wire: the topics' messages (index = Topic), then each service's request
// (kTopicCount + Service), then each service's reply (kTopicCount + kServiceCount + Service).
using WireMessage =
    std::variant<core::Keyframe, core::DetectionSet, core::Scan, core::LoopClosure, core::Ack,
                 core::Reject, core::MapEvent, core::EdgeStateReport, core::CategoryVector,
                 core::MapQueryRequest, core::LocalizeRequest,
                 core::RouteRequest, core::ConfigRequest, core::JunctionsRequest, core::SnapshotRequest,
                 core::ImportRequest, core::ImportPriorRequest, core::EdgeRequest, core::MapQueryReply,
                 core::LocalizeReply, core::RouteReply, core::ConfigReply, core::JunctionsReply,
                 core::SnapshotReply, core::ImportReply, core::ImportPriorReply, core::EdgeReply>;
inline constexpr size_t kServiceCount = std::variant_size_v<Request>;

// The WireMessage index of `Core`.
template <typename Core>
inline constexpr size_t kWireIndex = internal::IndexIn<Core, WireMessage>::value;
inline size_t WireIndexOf(Topic topic) { return static_cast<size_t>(topic); }
inline size_t RequestWireIndex(Service service) { return kTopicCount + static_cast<size_t>(service); }
inline size_t ReplyWireIndex(Service service) {
  return kTopicCount + kServiceCount + static_cast<size_t>(service);
}
// Requests and replies carry a header (client id, sequence number); topic messages do not.
template <typename Core>
inline constexpr bool kHasHeader = kWireIndex<Core> >= static_cast<size_t>(kTopicCount);
template <typename Core>
inline constexpr bool kIsReply = kWireIndex<Core> >= kTopicCount + kServiceCount;

// Calls f(std::type_identity<Core>{}) with the WireMessage alternative `index` and returns what
// f returns.
template <typename F>
auto ForWireType(size_t index, F&& f) {
  return internal::ForAlternative<WireMessage>(
      index, std::forward<F>(f), std::make_index_sequence<std::variant_size_v<WireMessage>>{});
}

// Calls f(std::type_identity<Core>{}) with the core type of `topic`.
template <typename F>
auto ForTopicType(Topic topic, F&& f) {
  return internal::ForAlternative<TopicMessage>(
      static_cast<size_t>(topic), std::forward<F>(f),
      std::make_index_sequence<std::variant_size_v<TopicMessage>>{});
}

// Calls f(std::type_identity<CoreRequest>{}) for `service`; the reply type is ReplyOf<CoreRequest>.
template <typename F>
auto ForServiceType(Service service, F&& f) {
  return internal::ForAlternative<Request>(
      static_cast<size_t>(service), std::forward<F>(f),
      std::make_index_sequence<std::variant_size_v<Request>>{});
}

// The core reply type that answers `CoreRequest`.
template <typename CoreRequest>
using ReplyOf = std::variant_alternative_t<internal::IndexIn<CoreRequest, Request>::value, Reply>;

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_MESSAGE_DISPATCH_H_
