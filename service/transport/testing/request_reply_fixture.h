// The request/reply conformance suite's fixture and helpers, shared by its two files: the call
// mechanics (request_reply_test.cc) and the field-by-field payloads (request_reply_fields_test.cc).
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_TESTING_REQUEST_REPLY_FIXTURE_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_TESTING_REQUEST_REPLY_FIXTURE_H_

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "service/transport/testing/test_messages.h"
#include "service/transport/testing/test_transport.h"

namespace placegraph::transport::testing {

inline core::MapQueryRequest StatusQuery(uint64_t tag) {
  core::MapQueryRequest request;
  request.kind = core::MapQueryKind::kStatus;
  request.map_id = "floor-3";
  request.entity_id = tag;
  return request;
}

// Answers map_query with keyframes_total set to the request's entity_id, so each caller can tell
// its own reply from another's.
inline Reply EchoEntityId(const Request& request) {
  core::MapQueryReply reply;
  reply.keyframes_total = std::get<core::MapQueryRequest>(request).entity_id;
  return reply;
}

class RequestReply : public ::testing::TestWithParam<VendorPair> {
 protected:
  std::unique_ptr<DdsTransport> Client(const std::string& name) {
    return MakeTransport(GetParam().sender, Domain(0), name);
  }
  std::unique_ptr<DdsTransport> Server(const std::string& name) {
    return MakeTransport(GetParam().receiver, Domain(0), name);
  }
};

}  // namespace placegraph::transport::testing

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_TESTING_REQUEST_REPLY_FIXTURE_H_
