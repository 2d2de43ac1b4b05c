// CreateTransport(): the one place that maps a Vendor to its adapter.
#include "service/transport/cyclonedds/cyclonedds_transport.h"
#include "service/transport/fastdds/fastdds_transport.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport {
namespace {

template <typename Adapter>
Result<std::unique_ptr<TransportInterface>> Upcast(Result<std::unique_ptr<Adapter>> transport) {
  if (!transport.ok()) return transport.status();
  return std::unique_ptr<TransportInterface>(std::move(*transport));
}

}  // namespace

Result<std::unique_ptr<TransportInterface>> CreateTransport(Vendor vendor,
                                                            const TransportOptions& options) {
  if (Status valid = options.Validate(); !valid.ok()) return valid;
  switch (vendor) {
    case Vendor::kFastDds:
      return Upcast(fastdds::FastDdsTransport::Create(options));
    case Vendor::kCycloneDds:
      return Upcast(cyclonedds::CycloneDdsTransport::Create(options));
  }
  return InvalidArgument("unknown DDS vendor " + std::to_string(static_cast<int>(vendor)));
}

}  // namespace placegraph::transport
