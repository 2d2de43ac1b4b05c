// The protobuf importers' fuzz targets call this once (LLVMFuzzerInitialize): protobuf logs
// every malformed string it is fed, which would make stderr the bottleneck of the run.
#ifndef PLACEGRAPH_TESTS_FUZZ_QUIET_PROTOBUF_H_
#define PLACEGRAPH_TESTS_FUZZ_QUIET_PROTOBUF_H_

#include <google/protobuf/stubs/logging.h>

namespace placegraph::fuzz {

inline void QuietProtobuf() {
  google::protobuf::SetLogHandler([](google::protobuf::LogLevel, const char*, int, const std::string&) {});
}

}  // namespace placegraph::fuzz

#endif  // PLACEGRAPH_TESTS_FUZZ_QUIET_PROTOBUF_H_
