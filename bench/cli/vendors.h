// The DDS vendors a query benchmark measures: the one --dds names, or both.
#ifndef PLACEGRAPH_BENCH_CLI_VENDORS_H_
#define PLACEGRAPH_BENCH_CLI_VENDORS_H_

#include <string>
#include <vector>

#include "service/core/status.h"
#include "service/options/flags.h"
#include "service/transport/transport_interface.h"

namespace placegraph::bench {

// Defines --dds (empty: both vendors) and --domain (`first_domain`; the next one is used too).
inline void DefineVendorFlags(options::Flags& flags, int first_domain) {
  flags.DefineString("dds", "", "fastdds|cyclonedds", "measure only this DDS vendor (default: both)");
  flags.DefineInt("domain", first_domain, 0, 231, "N", "DDS domain of placegraphd (ddsperf uses the next)");
}

inline Result<std::vector<transport::Vendor>> VendorsOf(const options::Flags& flags) {
  if (flags.GetString("dds").empty()) return std::vector{transport::Vendor::kFastDds, transport::Vendor::kCycloneDds};
  Result<transport::Vendor> vendor = transport::ParseVendor(flags.GetString("dds"));
  if (!vendor.ok()) return vendor.status();
  return std::vector{*vendor};
}

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_CLI_VENDORS_H_
