// Laser scanner models for junction training and evaluation: geometry, noise and how each
// loses readings (runs of missing returns), applied after LaserScanner casts the rays.
#ifndef PLACEGRAPH_CLIENT_SIM_SCANNER_MODELS_H_
#define PLACEGRAPH_CLIENT_SIM_SCANNER_MODELS_H_

#include <string>
#include <vector>

#include "client/sim/laser_scanner.h"
#include "client/sim/rng.h"
#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct DropoutOptions {
  double run_start_probability = 0.0;  // chance a beam with a return starts a run of missing readings
  int max_run_beams = 12;              // a run's length is uniform in 1..this (dark or glossy surfaces)
  double isolated_probability = 0.0;   // chance any other return is missing alone
  float missing_range_m = 0.f;         // what a missing reading reports (URG-like scanners: 0, an error code)
  bool reports_qualities = true;       // false: the scan carries no qualities (empty vector)

  // Names the broken rule: probabilities in [0, 1], max_run_beams >= 1, missing_range_m >= 0.
  Status Validate() const;
};

struct ScannerModel {
  std::string name;         // "sick-180", "urg-270", "lidar-360"
  ScanOptions scan;         // geometry, range, noise, weak beams
  DropoutOptions dropouts;  // missing readings
};

// 180° at 1°, 12 m: the paper's sector and range (a SICK LMS-like front scanner).
ScannerModel Sick180();
// 270° in 726 beams, 5.6 m, 2 cm noise, no qualities, missing returns as 0 in runs: a Hokuyo
// URG-04LX-like scanner.
ScannerModel Urg270();
// 360° at 0.5° from -180°, 12 m: an RPLIDAR-like spinning scanner (the paper's own sensor type).
ScannerModel Lidar360();
// The three, in that order.
std::vector<ScannerModel> StandardScannerModels();

// Drops readings of beams that have a return (range < range_max) per `options`; no-returns stay.
void ApplyDropouts(const DropoutOptions& options, double range_max_m, LaserReadings& readings, Rng& rng);

// The wire scan of `readings` taken with `model` (pose and ids left default).
core::Scan ToCoreScan(const ScannerModel& model, LaserReadings readings);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_SCANNER_MODELS_H_
