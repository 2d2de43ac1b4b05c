// placegraph-fuzz-json: random text into the small JSON reader (client/json) under the CLI's
// observation files and the tests' view of --json output.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "client/json/json_value.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  placegraph::json::JsonValue::Parse(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
