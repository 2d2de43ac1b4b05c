#include "service/transport/robot_identity.h"

namespace placegraph::transport {

std::string IngestPartition(const SecurityOptions& security, bool writer) {
  if (!security.enabled()) return "";
  return writer ? security.identity_name : "*";
}

std::optional<std::string> WrongIdentity(const std::optional<std::vector<std::string>>& partitions,
                                         const std::string& robot_id) {
  if (!partitions) return std::string();
  if (partitions->size() == 1 && partitions->front() == robot_id) return std::nullopt;
  std::string identity;
  for (const std::string& partition : *partitions) {
    identity += (identity.empty() ? "" : ",") + partition;
  }
  return identity;
}

}  // namespace placegraph::transport
