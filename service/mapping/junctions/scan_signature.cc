#include "service/mapping/junctions/scan_signature.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace placegraph::mapping::junctions {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The angle in [-pi, pi).
double Wrap(double a) {
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

struct Beam {
  double angle;  // radians, wrapped
  double depth;  // metres
};

}  // namespace

Status ScanSignatureOptions::Validate() const {
  if (!(min_quality >= 0.0)) return InvalidArgument("signature: min_quality must be >= 0");
  if (!(sector_min_deg >= -180.0 && sector_min_deg < sector_max_deg && sector_max_deg <= 180.0)) {
    return InvalidArgument("signature: the sector must satisfy -180 <= sector_min_deg < sector_max_deg <= 180");
  }
  if (num_bins < 2) return InvalidArgument("signature: num_bins (N_b) must be >= 2");
  if (!(binary_free_m > 0.0 && binary_free_m < range_normaliser_m)) {
    return InvalidArgument("signature: 0 < binary_free_m < range_normaliser_m must hold");
  }
  if (!(min_range_m >= 0.0)) return InvalidArgument("signature: min_range_m must be >= 0");
  if (!(min_usable_fraction >= 0.0 && min_usable_fraction <= 1.0)) {
    return InvalidArgument("signature: min_usable_fraction must be in [0, 1]");
  }
  if (min_usable_beams < 2) return InvalidArgument("signature: min_usable_beams must be >= 2");
  return Status::Ok();
}

Result<std::vector<float>> ScanSignature(const core::Scan& scan, const ScanSignatureOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  const double increment = scan.angle_increment_rad;
  if (!std::isfinite(scan.angle_min_rad) || !std::isfinite(increment) || !(increment > 0.0)) {
    return InvalidArgument("scan: angle_min must be finite and angle_increment finite and > 0");
  }
  if (!(scan.range_max_m > 0.0f)) return InvalidArgument("scan: range_max_m must be > 0");
  if (!scan.qualities.empty() && scan.qualities.size() != scan.ranges_m.size()) {
    return InvalidArgument("scan: " + std::to_string(scan.qualities.size()) + " qualities for " +
                           std::to_string(scan.ranges_m.size()) + " ranges");
  }
  const size_t n = scan.ranges_m.size();
  if (n > 1 && static_cast<double>(n - 1) * increment > kTwoPi + 0.5 * increment) {
    return InvalidArgument("scan: its beams span more than 360 degrees");
  }

  const double sector_min = options.sector_min_deg * kDegree;
  const double sector_max = options.sector_max_deg * kDegree;
  const double range_max = scan.range_max_m;
  std::vector<Beam> usable;
  usable.reserve(n);
  size_t in_sector = 0, usable_in_sector = 0;
  for (size_t i = 0; i < n; ++i) {
    const double angle = Wrap(scan.angle_min_rad + static_cast<double>(i) * increment);
    const bool inside = angle >= sector_min && angle <= sector_max;
    in_sector += inside ? 1 : 0;
    const float r = scan.ranges_m[i];
    double depth;
    if (r >= scan.range_max_m) {
      depth = options.range_normaliser_m;  // no return: open space
    } else if (!(r >= options.min_range_m) || (!scan.qualities.empty() && !(scan.qualities[i] >= options.min_quality))) {
      continue;  // NaN, negative, below the minimum range, or too weak: filled in below
    } else {
      depth = std::min(static_cast<double>(r), range_max);
    }
    usable_in_sector += inside ? 1 : 0;
    usable.push_back({angle, depth});
  }
  const size_t required = std::max(static_cast<size_t>(options.min_usable_beams),
                                   static_cast<size_t>(std::ceil(options.min_usable_fraction * in_sector)));
  if (usable_in_sector < required) {
    return InvalidArgument("scan: " + std::to_string(usable_in_sector) + " usable beams in the signature sector of " +
                           std::to_string(in_sector) + ", " + std::to_string(required) + " needed");
  }
  std::sort(usable.begin(), usable.end(), [](const Beam& a, const Beam& b) { return a.angle < b.angle; });

  std::vector<float> signature(static_cast<size_t>(options.num_bins));
  const double width = (sector_max - sector_min) / options.num_bins;
  for (int b = 0; b < options.num_bins; ++b) {
    const double centre = sector_min + (b + 0.5) * width;
    // Linear interpolation between the nearest usable beams on either side of the bin centre.
    const auto above = std::lower_bound(usable.begin(), usable.end(), centre,
                                        [](const Beam& beam, double a) { return beam.angle < a; });
    double depth;
    if (above == usable.begin()) {
      depth = above->depth;
    } else if (above == usable.end()) {
      depth = usable.back().depth;
    } else {
      const Beam& lo = *std::prev(above);
      const double span = above->angle - lo.angle;
      const double t = span > 0.0 ? (centre - lo.angle) / span : 0.0;
      depth = lo.depth + t * (above->depth - lo.depth);
    }
    signature[static_cast<size_t>(b)] =
        options.feature == SignatureFeature::kAnalog
            ? static_cast<float>(std::min(depth, options.range_normaliser_m) / options.range_normaliser_m)
            : (depth > options.binary_free_m ? 1.f : 0.f);
  }
  return signature;
}

}  // namespace placegraph::mapping::junctions
