// The --dds spelling of a vendor, for the benchmark's child processes and its report.
#ifndef PLACEGRAPH_BENCH_INGEST_VENDOR_NAME_H_
#define PLACEGRAPH_BENCH_INGEST_VENDOR_NAME_H_

#include "service/transport/transport_interface.h"

namespace placegraph::bench {

inline const char* VendorName(transport::Vendor vendor) {
  return vendor == transport::Vendor::kFastDds ? "fastdds" : "cyclonedds";
}

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_INGEST_VENDOR_NAME_H_
