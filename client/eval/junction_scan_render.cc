#include "client/eval/junction_scan_render.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "client/train/junction_class_names.h"
#include "service/mapping/junctions/scan_signature.h"

namespace placegraph::eval {
namespace {

constexpr int kSignatureHeight = 120;  // pixels of the signature strip below the plan

}  // namespace

Status RenderJunctionScan(const sim::World& world, const std::vector<uint32_t>& corridors,
                          const sim::LabelledScan& scan, core::JunctionType predicted,
                          const std::filesystem::path& png, const JunctionScanRenderOptions& options) {
  const sim::OccupancyGrid& grid = world.grid;
  const double yaw = scan.scan.pose.yaw();
  const Eigen::Vector2d pos = scan.scan.pose.translation.head<2>();
  const int half = static_cast<int>(options.half_extent_m / grid.resolution());
  const int k = std::max(1, options.pixels_per_cell);
  const sim::CellIndex centre = grid.WorldToCell(pos);
  const int side = 2 * half + 1;
  cv::Mat image(side * k + kSignatureHeight, side * k, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<uint8_t> is_corridor(world.labels.max_label() + 1, 0);
  for (const uint32_t l : corridors) {
    if (l < is_corridor.size()) is_corridor[l] = 1;
  }
  // Image row 0 is the top: world y grows upwards.
  const auto to_pixel = [&](sim::CellIndex c) {
    return cv::Point((c.x - centre.x + half) * k + k / 2, (half - (c.y - centre.y)) * k + k / 2);
  };
  for (int dy = -half; dy <= half; ++dy) {
    for (int dx = -half; dx <= half; ++dx) {
      const sim::CellIndex c{centre.x + dx, centre.y + dy};
      cv::Scalar colour(90, 90, 90);
      if (grid.IsFree(c)) {
        const uint32_t l = world.labels.LabelAt(c);
        colour = l < is_corridor.size() && is_corridor[l] ? cv::Scalar(235, 225, 200) : cv::Scalar(255, 255, 255);
      } else if (!grid.Contains(c) || grid.at(c) == sim::CellState::kUnknown) {
        colour = cv::Scalar(190, 190, 190);
      }
      const cv::Point p = to_pixel(c);
      cv::rectangle(image, cv::Rect(p.x - k / 2, p.y - k / 2, k, k), colour, cv::FILLED);
    }
  }
  const core::Scan& s = scan.scan;
  for (size_t i = 0; i < s.ranges_m.size(); ++i) {
    const double a = yaw + s.angle_min_rad + static_cast<double>(i) * s.angle_increment_rad;
    const double r = s.ranges_m[i];
    const bool no_return = !(r < s.range_max_m);
    const bool invalid = !(r >= 0.05);
    const double shown = no_return ? s.range_max_m : invalid ? 0.3 : r;
    const Eigen::Vector2d end = pos + shown * Eigen::Vector2d(std::cos(a), std::sin(a));
    const cv::Scalar colour = no_return ? cv::Scalar(0, 200, 0) : invalid ? cv::Scalar(255, 0, 255) : cv::Scalar(0, 0, 255);
    cv::circle(image, to_pixel(grid.WorldToCell(end)), 1, colour, cv::FILLED);
  }
  const cv::Point robot = to_pixel(centre);
  const Eigen::Vector2d ahead = pos + 1.0 * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  cv::arrowedLine(image, robot, to_pixel(grid.WorldToCell(ahead)), cv::Scalar(255, 0, 0), 2);
  const std::string title = "truth " + std::string(train::JunctionClassName(scan.truth)) + "  predicted " +
                            std::string(train::JunctionClassName(predicted)) + "  " + scan.scanner;
  cv::putText(image, title, cv::Point(4, 16), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1);

  // The signature, left (+90°) to right (−90°) as the robot sees it, 4 m marked.
  mapping::junctions::ScanSignatureOptions signature_options;
  Result<std::vector<float>> signature = mapping::junctions::ScanSignature(s, signature_options);
  const int top = side * k;
  const int strip = kSignatureHeight - 10;
  if (signature.ok()) {
    const int n = static_cast<int>(signature->size());
    const double w = static_cast<double>(image.cols) / n;
    for (int i = 0; i < n; ++i) {
      const float v = (*signature)[static_cast<size_t>(n - 1 - i)];
      const int h = static_cast<int>(v * strip);
      cv::rectangle(image, cv::Point(static_cast<int>(i * w), top + kSignatureHeight - h),
                    cv::Point(static_cast<int>((i + 1) * w) - 1, top + kSignatureHeight - 1), cv::Scalar(160, 80, 0),
                    cv::FILLED);
    }
    const int y4 = top + kSignatureHeight - static_cast<int>(signature_options.binary_free_m /
                                                             signature_options.range_normaliser_m * strip);
    cv::line(image, cv::Point(0, y4), cv::Point(image.cols - 1, y4), cv::Scalar(0, 0, 0), 1);
  }
  if (!cv::imwrite(png.string(), image)) return InvalidArgument("cannot write " + png.string());
  return Status::Ok();
}

}  // namespace placegraph::eval
