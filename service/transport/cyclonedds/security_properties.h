// Maps the neutral SecurityOptions onto a Cyclone DDS 0.10 participant: the dds.sec.* QoS
// properties naming Debian's libdds_security_{auth,ac,crypto} plugins and the six files.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_SECURITY_PROPERTIES_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_SECURITY_PROPERTIES_H_

#include <dds/dds.h>

#include "service/transport/security_options.h"

namespace placegraph::transport::cyclonedds {

// Sets the dds.sec.* properties of `security` on a participant QoS; a no-op when security is off.
void SetSecurityProperties(const SecurityOptions& security, dds_qos_t* qos);

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_SECURITY_PROPERTIES_H_
