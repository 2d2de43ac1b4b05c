// The LIDAR signature of a scan (lidar-signature-node-classification §3.1): N_b depths across
// the frontal sector, the SVM junction classifier's feature vector. Any scanner geometry.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SCAN_SIGNATURE_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SCAN_SIGNATURE_H_

#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::mapping::junctions {

enum class SignatureFeature {
  kAnalog = 0,  // depth at the bin centre / range_normaliser_m, capped at 1 (§3.1, strategy 1)
  kBinary = 1,  // 1 when the depth at the bin centre exceeds binary_free_m, else 0 (§3.1, strategy 2)
};

struct ScanSignatureOptions {
  double min_quality = 10.0;          // readings of lower reflected strength are discarded, §3.1
  double sector_min_deg = -90.0;      // first bin's edge, from the heading (left positive), §3.1
  double sector_max_deg = 90.0;       // last bin's edge, §3.1
  int num_bins = 50;                  // N_b, §3.1 and §5 (Fig. 7a)
  double range_normaliser_m = 12.0;   // analog feature: depth / this (the paper's 12 m LIDAR range)
  double binary_free_m = 4.0;         // T_h, binary feature threshold, §3.1 (Fig. 5)
  double min_range_m = 0.05;          // ranges below this are no reading (scanners' error codes)
  double min_usable_fraction = 0.5;   // share of the sector's beams that must be usable
  int min_usable_beams = 10;          // and at least this many
  SignatureFeature feature = SignatureFeature::kAnalog;  // the paper prefers analog (Fig. 7a)

  // Names the broken rule: quality >= 0; -180 <= sector_min < sector_max <= 180; N_b >= 2;
  // 0 < binary_free_m < range_normaliser_m; min_range >= 0; fraction in [0, 1]; beams >= 2.
  Status Validate() const;
};

// The signature d = (d_1 .. d_N_b) of `scan`, bin i centred at sector_min + (i + 0.5) * width.
// Each beam reads as one of:
//  - no return, open space: range >= range_max_m or +inf (whatever its quality): depth
//    range_normaliser_m;
//  - invalid, filled by linear interpolation in angle between the nearest usable beams:
//    NaN, -inf, negative, below min_range_m, or quality < min_quality;
//  - a return: its range, capped at range_max_m.
// An empty `qualities` means the scanner reports none (every return passes the cut). Beam
// angles are taken modulo 360°, so 180°, 270° and 360° scanners (any angle_min) all work;
// bins outside the scanner's field of view take the nearest usable beam's depth.
// InvalidArgument when the options do not validate, the scan's geometry is broken
// (increment <= 0 or non-finite, range_max <= 0, qualities of another length, more than
// 360° of beams), or fewer than the required usable beams fall in the sector.
Result<std::vector<float>> ScanSignature(const core::Scan& scan, const ScanSignatureOptions& options);

}  // namespace placegraph::mapping::junctions

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SCAN_SIGNATURE_H_
