#include "client/train/path_junction_scans.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "client/sim/junction_pose_sampler.h"
#include "client/sim/junction_truth.h"
#include "client/sim/tour_planner.h"

namespace placegraph::train {
namespace {

// `keep` of `from`, evenly spaced (all when there are fewer).
std::vector<sim::JunctionScanPose> EvenPick(const std::vector<sim::JunctionScanPose>& from, int keep) {
  if (keep <= 0 || from.empty()) return {};
  if (static_cast<size_t>(keep) >= from.size()) return from;
  std::vector<sim::JunctionScanPose> out;
  for (size_t k = 0; k < static_cast<size_t>(keep); ++k) out.push_back(from[k * from.size() / keep]);
  return out;
}

}  // namespace

Status PathScanDraw::Validate() const {
  if (robots < 1) return InvalidArgument("path scans: robots must be >= 1");
  if (!(spacing_m > 0)) return InvalidArgument("path scans: spacing_m must be > 0");
  if (!(heading_noise_deg >= 0)) return InvalidArgument("path scans: heading_noise_deg must be >= 0");
  if (junction_scans < 0 || none_scans < 0) return InvalidArgument("path scans: scan counts must be >= 0");
  return gate.Validate();
}

Result<std::vector<sim::LabelledScan>> DrawPathJunctionScans(const sim::World& world,
                                                             const std::vector<uint32_t>& corridors,
                                                             const sim::JunctionScanSetOptions& options,
                                                             const PathScanDraw& draw) {
  if (Status s = options.Validate(); !s.ok()) return s;
  if (Status s = draw.Validate(); !s.ok()) return s;
  sim::TourOptions tours;
  tours.num_robots = draw.robots;
  tours.seed = draw.seed;
  Result<sim::TourPlan> plan = sim::PlanTours(world, tours);
  if (!plan.ok()) return plan.status();
  const sim::JunctionTruth truth(world.grid, world.labels, corridors, options.truth);
  const sim::JunctionPoseSampler sampler(world.grid, world.labels, truth, options.poses);
  sim::Rng rng(draw.seed);
  std::vector<sim::JunctionScanPose> junction_poses, none_poses;
  for (const sim::Tour& tour : plan->tours) {
    mapping::junction_layer::StraightMotionGate gate(draw.gate);
    for (size_t i = 1; i < tour.path.size(); ++i) {
      const Eigen::Vector2d a = tour.path[i - 1], b = tour.path[i];
      const double length = (b - a).norm();
      if (length <= 0) continue;
      const double travel = std::atan2(b.y() - a.y(), b.x() - a.x());
      for (double s = 0; s < length; s += draw.spacing_m) {
        const Eigen::Vector2d p = a + (s / length) * (b - a);
        if (!gate.Add(p, travel)) continue;
        const std::optional<core::JunctionType> type = sampler.TruthAt(p, travel);
        if (!type) continue;
        sim::JunctionScanPose pose{p, travel + draw.heading_noise_deg * std::numbers::pi / 180 * rng.Normal(), *type};
        (*type == core::JunctionType::kNone ? none_poses : junction_poses).push_back(pose);
      }
    }
  }
  std::vector<std::unique_ptr<sim::LaserScanner>> lasers;
  for (const sim::ScannerModel& m : options.scanners) lasers.push_back(std::make_unique<sim::LaserScanner>(world.grid, m.scan));
  std::vector<sim::LabelledScan> out;
  for (const auto& poses : {EvenPick(junction_poses, draw.junction_scans), EvenPick(none_poses, draw.none_scans)}) {
    for (const sim::JunctionScanPose& pose : poses) {
      const size_t m = out.size() % options.scanners.size();
      out.push_back({sim::TakeJunctionScan(*lasers[m], options.scanners[m], world.grid, options.clutter, pose, rng),
                     pose.truth, options.scanners[m].name, draw.building});
    }
  }
  return out;
}

}  // namespace placegraph::train
