// How DDS Security binds a robot's samples to its certificate: its ingest writers publish in
// the partition named after the certificate's CN (its permissions allow no other), the daemon
// reads every partition and refuses a sample whose robot_id is not its writer's partition.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_ROBOT_IDENTITY_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_ROBOT_IDENTITY_H_

#include <optional>
#include <string>
#include <vector>

#include "service/transport/security_options.h"

namespace placegraph::transport {

// The partition of an ingest writer (`writer`) or reader: "" (the default) without security,
// else the identity's CN for a writer and "*" (every robot's) for a reader.
std::string IngestPartition(const SecurityOptions& security, bool writer);

// nullopt when `partitions` (a writer's, nullopt when discovery never told them) are exactly
// {robot_id}; otherwise the identity the writer has, for the reject ("" when none).
std::optional<std::string> WrongIdentity(const std::optional<std::vector<std::string>>& partitions,
                                         const std::string& robot_id);

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_ROBOT_IDENTITY_H_
