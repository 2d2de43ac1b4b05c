// Compile-time dispatch from a Topic or Service value to its core message types, for the vendor
// adapters that build one typed endpoint per topic (cyclonedds/; fastdds/ has its own copy).
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_MESSAGE_DISPATCH_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_MESSAGE_DISPATCH_H_

#include <cstddef>
#include <type_traits>
#include <utility>
#include <variant>

#include "service/transport/transport_interface.h"

namespace placegraph::transport {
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

// Calls f(std::type_identity<Core>{}) with the core type of `topic` (the TopicMessage alternative
// of the same index) and returns what f returns.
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

inline constexpr size_t kServiceCount = std::variant_size_v<Request>;

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_MESSAGE_DISPATCH_H_
