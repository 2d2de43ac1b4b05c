// CreateTransport(), CreateParticipant() and CheckLoopbackConfinement(): the one place that maps
// a Vendor to its adapter.
#include "service/transport/dds_transport.h"
#include "service/transport/participant_interface.h"
#include "service/transport/transport_interface.h"
#include "service/transport/vendor_adapters.h"

namespace placegraph::transport {

Result<std::unique_ptr<ParticipantInterface>> CreateParticipant(Vendor vendor,
                                                                const TransportOptions& options) {
  if (Status valid = options.Validate(); !valid.ok()) return valid;
  switch (vendor) {
    case Vendor::kFastDds:
      return fastdds::CreateParticipant(options);
    case Vendor::kCycloneDds:
      return cyclonedds::CreateParticipant(options);
  }
  return InvalidArgument("unknown DDS vendor " + std::to_string(static_cast<int>(vendor)));
}

Status CheckLoopbackConfinement(Vendor vendor, const TransportOptions& options) {
  if (!LoopbackRequired(options)) return Status::Ok();
  switch (vendor) {
    case Vendor::kFastDds:
      return fastdds::CheckLoopbackConfinement(options);
    case Vendor::kCycloneDds:
      return cyclonedds::CheckLoopbackConfinement(options);
  }
  return InvalidArgument("unknown DDS vendor " + std::to_string(static_cast<int>(vendor)));
}

Result<std::unique_ptr<DdsTransport>> CreateDdsTransport(Vendor vendor,
                                                         const TransportOptions& options) {
  Result<std::unique_ptr<ParticipantInterface>> participant = CreateParticipant(vendor, options);
  if (!participant.ok()) return participant.status();
  return std::make_unique<DdsTransport>(std::move(*participant), options);
}

Result<std::unique_ptr<TransportInterface>> CreateTransport(Vendor vendor,
                                                            const TransportOptions& options) {
  Result<std::unique_ptr<DdsTransport>> transport = CreateDdsTransport(vendor, options);
  if (!transport.ok()) return transport.status();
  return std::unique_ptr<TransportInterface>(std::move(*transport));
}

}  // namespace placegraph::transport
