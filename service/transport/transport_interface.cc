#include "service/transport/transport_interface.h"

#include <array>
#include <cstdlib>

namespace placegraph::transport {
namespace {

// Each with its version: a changed type gets a new one (DESIGN.md). v2: RejectReason grew, which
// changed Reject and MapQueryReply (its RejectCount); v3 rejects, v4 map_query: it grew again
// (unknown_edge, bad_value, bad_category_vector, robot_identity_mismatch) with SampleKind
// (edge_state, category_vector), MapQueryRequest a category list, PlaceInfo its vectors.
// v2/junctions: JunctionInfo grew an origin and CorridorEdgeInfo a width (the prior layer).
constexpr std::array<const char*, kTopicCount> kTopicNames = {
    "v1/keyframes", "v1/detections", "v1/scans", "v1/loop_closures", "v1/acks", "v3/rejects",
    "v1/map_events", "v1/edge_states", "v1/category_vectors"};
constexpr std::array<const char*, std::variant_size_v<Request>> kServiceNames = {
    "v4/map_query", "v2/localize", "v2/route", "v1/config", "v2/junctions",
    "v1/snapshot", "v1/import", "v1/import_prior", "v1/edge"};
constexpr const char* kPrefix = "placegraph/";

}  // namespace

Topic TopicOf(const TopicMessage& message) { return static_cast<Topic>(message.index()); }
Service ServiceOf(const Request& request) { return static_cast<Service>(request.index()); }

std::string TopicName(Topic topic) {
  return std::string(kPrefix) + kTopicNames[static_cast<size_t>(topic)];
}
std::string ServiceRequestTopicName(Service service) {
  return std::string(kPrefix) + kServiceNames[static_cast<size_t>(service)] + "/request";
}
std::string ServiceReplyTopicName(Service service) {
  return std::string(kPrefix) + kServiceNames[static_cast<size_t>(service)] + "/reply";
}

Status TransportOptions::Validate() const {
  // Fast DDS and Cyclone both derive UDP ports from the domain id; 232 is the last valid one.
  if (domain_id < 0 || domain_id > 232) return InvalidArgument("domain_id must be in [0, 232]");
  if (ingest_history_limit <= 0) return InvalidArgument("ingest_history_limit must be positive");
  if (participant_name.empty()) return InvalidArgument("participant_name must not be empty");
  if (announcement_period.count() < 0) return InvalidArgument("announcement_period must not be negative");
  if (Status secure = security.Validate(); !secure.ok()) return secure;
  return Status::Ok();
}

bool LoopbackRequired(const TransportOptions& options) {
  if (options.require_loopback) return true;
  const char* env = std::getenv("PLACEGRAPH_LOOPBACK_ONLY");
  return env != nullptr && std::string(env) == "1";
}

Result<Vendor> ParseVendor(const std::string& name) {
  if (name == "fastdds") return Vendor::kFastDds;
  if (name == "cyclonedds") return Vendor::kCycloneDds;
  return InvalidArgument("unknown DDS vendor '" + name + "' (expected fastdds or cyclonedds)");
}

}  // namespace placegraph::transport
