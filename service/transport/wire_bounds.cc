#include "service/transport/wire_bounds.h"

namespace placegraph::transport {

Status CheckString(std::string_view field, const std::string& value, size_t bound) {
  if (value.size() > bound) {
    return InvalidArgument(std::string(field) + " has " + std::to_string(value.size()) +
                           " characters, the IDL allows at most " + std::to_string(bound));
  }
  if (value.find('\0') != std::string::npos) {
    return InvalidArgument(std::string(field) + " contains a NUL character");
  }
  return Status::Ok();
}

Status CheckSequence(std::string_view field, size_t size, size_t bound) {
  if (size > bound) {
    return InvalidArgument(std::string(field) + " has " + std::to_string(size) +
                           " elements, the IDL allows at most " + std::to_string(bound));
  }
  return Status::Ok();
}

Status CheckEnum(std::string_view field, uint32_t value, uint32_t count) {
  if (value >= count) {
    return InvalidArgument(std::string(field) + " has value " + std::to_string(value) +
                           ", outside the IDL enum (0.." + std::to_string(count - 1) + ")");
  }
  return Status::Ok();
}

}  // namespace placegraph::transport
