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

void WireCheck::PrefixElement(std::string_view label, size_t index) {
  status_ = Status(status_.code(), std::string(label) + "[" + std::to_string(index) + "]: " +
                                       status_.message());
}

std::string ReplyMessageOf(const Status& status) {
  std::string message = status.message().substr(0, idl::kTextLength);
  return message.substr(0, message.find('\0'));
}

Status ReplyStatusOf(uint32_t error_code, std::string message) {
  if (error_code >= idl::kErrorCodeCount) {
    return Internal("reply carried unknown error code " + std::to_string(error_code) + ": " + message);
  }
  if (error_code == 0) return Status::Ok();
  return Status(static_cast<ErrorCode>(error_code), std::move(message));
}

}  // namespace placegraph::transport
