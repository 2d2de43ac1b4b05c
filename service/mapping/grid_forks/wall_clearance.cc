#include "service/mapping/grid_forks/wall_clearance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include <opencv2/imgproc.hpp>

namespace placegraph::mapping::grid_forks {

std::vector<float> WallClearance(const FreeSpaceGrid& grid) {
  // A one-cell wall border makes the grid's edge a wall.
  cv::Mat free(grid.height + 2, grid.width + 2, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      if (grid.free[grid.Index({x, y})] != 0) free.at<uint8_t>(y + 1, x + 1) = 255;
    }
  }
  cv::Mat distance;
  cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  std::vector<float> clearance(grid.free.size(), 0.0f);
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      // distanceTransform counts to the wall cell's centre; the wall's face is half a cell nearer.
      const float cells = distance.at<float>(y + 1, x + 1);
      clearance[grid.Index({x, y})] =
          cells > 0.0f ? static_cast<float>((cells - 0.5) * grid.resolution) : 0.0f;
    }
  }
  return clearance;
}

namespace {

// Per cell the centre of its nearest wall cell (the discrete Voronoi labels of the walls), in
// grid cells; the grid's one-cell wall border included (coordinates -1 and width / height).
std::vector<GridCell> NearestWalls(const FreeSpaceGrid& grid) {
  cv::Mat free(grid.height + 2, grid.width + 2, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      if (grid.free[grid.Index({x, y})] != 0) free.at<uint8_t>(y + 1, x + 1) = 255;
    }
  }
  cv::Mat distance, labels;
  cv::distanceTransform(free, distance, labels, cv::DIST_L2, 5, cv::DIST_LABEL_PIXEL);
  // Each wall pixel carries its own label: label -> where it is.
  std::vector<GridCell> wall_of_label(static_cast<size_t>(free.rows) * free.cols + 1);
  for (int y = 0; y < free.rows; ++y) {
    for (int x = 0; x < free.cols; ++x) {
      if (free.at<uint8_t>(y, x) != 0) continue;
      const int label = labels.at<int>(y, x);
      if (label >= 0 && static_cast<size_t>(label) < wall_of_label.size()) {
        wall_of_label[static_cast<size_t>(label)] = GridCell{x - 1, y - 1};
      }
    }
  }
  std::vector<GridCell> nearest(grid.free.size());
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const int label = labels.at<int>(y + 1, x + 1);
      nearest[grid.Index({x, y})] =
          label >= 0 && static_cast<size_t>(label) < wall_of_label.size() ? wall_of_label[static_cast<size_t>(label)]
                                                                          : GridCell{x, y};
    }
  }
  return nearest;
}

double FeatureAngle(GridCell at, GridCell wall_a, GridCell wall_b) {
  const Eigen::Vector2d a(wall_a.x - at.x, wall_a.y - at.y), b(wall_b.x - at.x, wall_b.y - at.y);
  if (a.norm() == 0.0 || b.norm() == 0.0) return 0.0;
  return std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

}  // namespace

std::vector<GridCell> SkeletonCandidates(const FreeSpaceGrid& grid, const std::vector<float>& clearance,
                                         double min_clearance_m, double spacing_m, double min_feature_angle_deg) {
  const std::vector<GridCell> nearest = NearestWalls(grid);
  const auto wall_near = [&](int x, int y) { return grid.Contains({x, y}) ? nearest[grid.Index({x, y})] : GridCell{x, y}; };
  constexpr std::array<std::pair<int, int>, 4> kDirections = {{{1, 0}, {0, 1}, {1, 1}, {1, -1}}};
  const auto at = [&](int x, int y) -> float {
    return grid.Contains({x, y}) ? clearance[grid.Index({x, y})] : 0.0f;
  };
  const int block = std::max(1, static_cast<int>(std::lround(spacing_m / grid.resolution)));
  std::map<std::pair<int, int>, GridCell> best;  // per block: its cell farthest from walls
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const float d = at(x, y);
      if (d <= 0.0f || d < min_clearance_m) continue;
      bool ridge = false;
      for (const auto& [dx, dy] : kDirections) {
        const float a = at(x + dx, y + dy), b = at(x - dx, y - dy);
        if (d >= a && d >= b && (d > a || d > b) &&
            FeatureAngle({x, y}, wall_near(x + dx, y + dy), wall_near(x - dx, y - dy)) >= min_feature_angle_deg) {
          ridge = true;
          break;
        }
      }
      if (!ridge) continue;
      const std::pair<int, int> key{x / block, y / block};
      auto it = best.find(key);
      if (it == best.end() || d > at(it->second.x, it->second.y)) best[key] = GridCell{x, y};
    }
  }
  std::vector<GridCell> candidates;
  candidates.reserve(best.size());
  for (const auto& [key, cell] : best) candidates.push_back(cell);
  return candidates;
}

}  // namespace placegraph::mapping::grid_forks
