// Maps the neutral SecurityOptions onto a Fast DDS 2.9 participant: the builtin PKI-DH,
// Access-Permissions and AES-GCM-GMAC plugins as participant properties (file: URIs).
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_SECURITY_PROPERTIES_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_SECURITY_PROPERTIES_H_

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "service/transport/security_options.h"

namespace placegraph::transport::fastdds {

// Adds the dds.sec.* properties of `security` to `qos`; a no-op when security is off.
void AddSecurityProperties(const SecurityOptions& security,
                           eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_SECURITY_PROPERTIES_H_
