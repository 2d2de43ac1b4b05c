// Which fastddsgen type carries each core message, and compile-time dispatch from a Topic or
// Service value to its core types. Used by FastDdsTransport to build its typed endpoints.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_TYPES_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_TYPES_H_

#include <cstddef>
#include <type_traits>
#include <utility>
#include <variant>

#include <fastdds/dds/topic/TypeSupport.hpp>

#include "placegraphPubSubTypes.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::fastdds {

template <typename Core>
struct WireType;

#define PLACEGRAPH_WIRE_TYPE(CoreType, WireName) \
  template <>                                    \
  struct WireType<core::CoreType> {              \
    using Wire = msg::WireName;                  \
    using PubSub = msg::WireName##PubSubType;    \
  }

PLACEGRAPH_WIRE_TYPE(Keyframe, Keyframe);
PLACEGRAPH_WIRE_TYPE(DetectionSet, DetectionSet);
PLACEGRAPH_WIRE_TYPE(Scan, Scan);
PLACEGRAPH_WIRE_TYPE(LoopClosure, LoopClosure);
PLACEGRAPH_WIRE_TYPE(Ack, Ack);
PLACEGRAPH_WIRE_TYPE(Reject, Reject);
PLACEGRAPH_WIRE_TYPE(MapEvent, MapEvent);
PLACEGRAPH_WIRE_TYPE(MapQueryRequest, MapQueryRequest);
PLACEGRAPH_WIRE_TYPE(MapQueryReply, MapQueryReply);
PLACEGRAPH_WIRE_TYPE(LocalizeRequest, LocalizeRequest);
PLACEGRAPH_WIRE_TYPE(LocalizeReply, LocalizeReply);
PLACEGRAPH_WIRE_TYPE(RouteRequest, RouteRequest);
PLACEGRAPH_WIRE_TYPE(RouteReply, RouteReply);

#undef PLACEGRAPH_WIRE_TYPE

template <typename Core>
using WireOf = typename WireType<Core>::Wire;

template <typename Core>
eprosima::fastdds::dds::TypeSupport TypeSupportOf() {
  return eprosima::fastdds::dds::TypeSupport(new typename WireType<Core>::PubSub());
}

namespace internal {

template <typename Variant, typename F, size_t... I>
auto ForAlternative(size_t index, F&& f, std::index_sequence<I...>) {
  using Result = decltype(f(std::type_identity<std::variant_alternative_t<0, Variant>>{}));
  Result result{};
  ((index == I ? (result = f(std::type_identity<std::variant_alternative_t<I, Variant>>{}), true)
               : false) ||
   ...);
  return result;
}

}  // namespace internal

// Calls f(std::type_identity<Core>{}) with the core type of `topic` (the TopicMessage alternative
// of the same index) and returns what f returns.
template <typename F>
auto ForTopicType(Topic topic, F&& f) {
  return internal::ForAlternative<TopicMessage>(
      static_cast<size_t>(topic), std::forward<F>(f),
      std::make_index_sequence<std::variant_size_v<TopicMessage>>{});
}

// Calls f(std::type_identity<CoreRequest>{}) for `service`; the reply type is the Reply
// alternative of the same index (ReplyOf).
template <typename F>
auto ForServiceType(Service service, F&& f) {
  return internal::ForAlternative<Request>(
      static_cast<size_t>(service), std::forward<F>(f),
      std::make_index_sequence<std::variant_size_v<Request>>{});
}

namespace internal {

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

// The core reply type that answers `CoreRequest`.
template <typename CoreRequest>
using ReplyOf = std::variant_alternative_t<internal::IndexIn<CoreRequest, Request>::value, Reply>;

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_TYPES_H_
