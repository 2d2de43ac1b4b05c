// CreateTransport(): the one place that maps a Vendor to its adapter.
#include "service/transport/fastdds/fastdds_transport.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport {

Result<std::unique_ptr<TransportInterface>> CreateTransport(Vendor vendor,
                                                            const TransportOptions& options) {
  if (Status valid = options.Validate(); !valid.ok()) return valid;
  switch (vendor) {
    case Vendor::kFastDds: {
      Result<std::unique_ptr<fastdds::FastDdsTransport>> transport =
          fastdds::FastDdsTransport::Create(options);
      if (!transport.ok()) return transport.status();
      return std::unique_ptr<TransportInterface>(std::move(*transport));
    }
    case Vendor::kCycloneDds:
      return Unavailable("Cyclone DDS transport not built yet");
  }
  return InvalidArgument("unknown DDS vendor " + std::to_string(static_cast<int>(vendor)));
}

}  // namespace placegraph::transport
