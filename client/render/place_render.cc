#include "client/render/place_render.h"

#include <cmath>
#include <map>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace placegraph::render {
namespace {

// Golden-ratio hues over the places' ranks (order of first keyframe): neighbours in time, which
// are usually neighbours in space, get well separated colours whatever their ids.
cv::Scalar RankColour(size_t rank) {
  const double hue = std::fmod(static_cast<double>(rank) * 0.618033988749895, 1.0) * 6.0;
  const double s = 0.85, v = 0.85;
  const int sector = static_cast<int>(hue);
  const double f = hue - sector, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    case 5: r = v; g = p; b = q; break;
    default: break;
  }
  return cv::Scalar(b * 255, g * 255, r * 255);
}

class Canvas {
 public:
  Canvas(const sim::World& world, int scale) : world_(world), scale_(scale) {
    const sim::GridGeometry& g = world.grid.geometry();
    image_ = cv::Mat(g.height * scale, g.width * scale, CV_8UC3);
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        const sim::CellIndex c{x, y};
        const cv::Rect cell(x * scale, (g.height - 1 - y) * scale, scale, scale);
        image_(cell).setTo(CellShade(c));
      }
    }
  }

  cv::Point ToPixel(const Eigen::Vector2d& p) const {
    const sim::GridGeometry& g = world_.grid.geometry();
    const Eigen::Vector2d cells = (p - g.origin) / g.resolution;
    return {static_cast<int>(std::lround(cells.x() * scale_)),
            static_cast<int>(std::lround((g.height - cells.y()) * scale_))};
  }

  // Text with a white halo so it reads over dots and walls alike.
  void Label(const std::string& text, cv::Point at, const cv::Scalar& colour, double size) {
    const int font = cv::FONT_HERSHEY_SIMPLEX;
    int baseline = 0;
    const cv::Size extent = cv::getTextSize(text, font, size, 1, &baseline);
    const cv::Point origin(at.x - extent.width / 2, at.y + extent.height / 2);
    cv::putText(image_, text, origin, font, size, cv::Scalar(255, 255, 255), 4, cv::LINE_AA);
    cv::putText(image_, text, origin, font, size, colour, 1, cv::LINE_AA);
  }

  cv::Mat& image() { return image_; }

 private:
  cv::Scalar CellShade(sim::CellIndex c) const {
    switch (world_.grid.at(c)) {
      case sim::CellState::kOccupied: return cv::Scalar(40, 40, 40);
      case sim::CellState::kUnknown: return cv::Scalar(150, 150, 150);
      case sim::CellState::kFree: break;
    }
    // Without room labels (a plain canvas) no free cell stands outside a room.
    const bool outside_rooms = !world_.labels.labels().empty() && world_.labels.LabelAt(c) == 0;
    return outside_rooms ? cv::Scalar(205, 205, 205) : cv::Scalar(255, 255, 255);
  }

  const sim::World& world_;
  int scale_;
  cv::Mat image_;
};

// Marker and colour (BGR) of a junction type; NONE is never a junction.
std::pair<cv::MarkerTypes, cv::Scalar> JunctionMarker(core::JunctionType type) {
  switch (type) {
    case core::JunctionType::kEnd: return {cv::MARKER_SQUARE, cv::Scalar(40, 40, 200)};
    case core::JunctionType::kT: return {cv::MARKER_TRIANGLE_UP, cv::Scalar(180, 60, 20)};
    case core::JunctionType::kL: return {cv::MARKER_DIAMOND, cv::Scalar(30, 140, 30)};
    case core::JunctionType::kCross: return {cv::MARKER_STAR, cv::Scalar(160, 30, 160)};
    case core::JunctionType::kNone: break;
  }
  return {cv::MARKER_TILTED_CROSS, cv::Scalar(0, 0, 0)};
}

// The junction layer over the places: corridor edges first, then the markers and ids.
void DrawJunctionLayer(Canvas& canvas, const RenderOptions& options, double text_size) {
  cv::Mat& image = canvas.image();
  std::map<uint64_t, cv::Point> at;
  for (const core::JunctionInfo& j : options.junctions) at[j.junction_id] = canvas.ToPixel({j.x, j.y});
  const int thick = std::max(2, options.pixels_per_cell);
  for (const core::CorridorEdgeInfo& e : options.corridors) {
    if (at.count(e.from_id) && at.count(e.to_id)) {
      cv::line(image, at[e.from_id], at[e.to_id], cv::Scalar(0, 140, 255), thick, cv::LINE_AA);
    }
  }
  const int size = 6 + 3 * options.pixels_per_cell;
  for (const core::JunctionInfo& j : options.junctions) {
    const auto [marker, colour] = JunctionMarker(j.type);
    cv::drawMarker(image, at[j.junction_id], cv::Scalar(255, 255, 255), marker, size, thick + 2, cv::LINE_AA);
    cv::drawMarker(image, at[j.junction_id], colour, marker, size, thick, cv::LINE_AA);
    canvas.Label("J" + std::to_string(j.junction_id), at[j.junction_id] + cv::Point(0, size), colour, text_size);
  }
}

}  // namespace

Status RenderOptions::Validate() const {
  if (pixels_per_cell < 1 || pixels_per_cell > 8) {
    return InvalidArgument("render: pixels_per_cell must be in [1, 8], got " + std::to_string(pixels_per_cell));
  }
  return Status::Ok();
}

Status RenderPlaces(const sim::World& world, const std::vector<RenderedKeyframe>& keyframes,
                    const std::vector<std::pair<uint64_t, uint64_t>>& edges,
                    const std::set<uint64_t>& flagged_places, const std::filesystem::path& png,
                    const RenderOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  try {
    Canvas canvas(world, options.pixels_per_cell);
    cv::Mat& image = canvas.image();
    const int dot = std::max(2, options.pixels_per_cell + 1);

    std::map<std::string, cv::Point> last_of_robot;
    for (const RenderedKeyframe& k : keyframes) {
      const cv::Point at = canvas.ToPixel(k.position);
      if (auto it = last_of_robot.find(k.robot_id); it != last_of_robot.end() && !k.relocalized) {
        cv::line(image, it->second, at, cv::Scalar(170, 170, 170), 1, cv::LINE_AA);
      }
      last_of_robot[k.robot_id] = at;
    }
    std::map<uint64_t, Eigen::Vector2d> sums;
    std::map<uint64_t, int> counts;
    std::map<uint64_t, cv::Scalar> colours;
    for (const RenderedKeyframe& k : keyframes) {
      if (k.place_id != 0 && !colours.count(k.place_id)) colours[k.place_id] = RankColour(colours.size());
    }
    for (const RenderedKeyframe& k : keyframes) {
      const cv::Point at = canvas.ToPixel(k.position);
      if (k.place_id == 0) {
        // Haloed, so an unplaced keyframe shows on walls too (drifted poses land there).
        cv::drawMarker(image, at, cv::Scalar(255, 255, 255), cv::MARKER_CROSS, 2 * dot, 3);
        cv::drawMarker(image, at, cv::Scalar(0, 0, 0), cv::MARKER_CROSS, 2 * dot, 1);
        continue;
      }
      cv::circle(image, at, dot, colours[k.place_id], cv::FILLED, cv::LINE_AA);
      sums.try_emplace(k.place_id, Eigen::Vector2d::Zero()).first->second += k.position;
      ++counts[k.place_id];
    }
    std::map<uint64_t, cv::Point> centroids;
    for (const auto& [id, sum] : sums) centroids[id] = canvas.ToPixel(sum / counts[id]);
    for (const auto& [a, b] : edges) {
      if (centroids.count(a) && centroids.count(b)) {
        cv::line(image, centroids[a], centroids[b], cv::Scalar(0, 0, 0), std::max(1, options.pixels_per_cell / 2),
                 cv::LINE_AA);
      }
    }
    const double text_size = 0.3 + 0.1 * options.pixels_per_cell;
    for (const auto& [id, at] : centroids) {
      canvas.Label(std::to_string(id), at, flagged_places.count(id) ? cv::Scalar(0, 0, 220) : cv::Scalar(0, 0, 0),
                   text_size);
    }
    DrawJunctionLayer(canvas, options, text_size);
    if (!options.title.empty()) {
      const cv::Size extent = cv::getTextSize(options.title, cv::FONT_HERSHEY_SIMPLEX, text_size, 1, nullptr);
      canvas.Label(options.title, cv::Point(6 + extent.width / 2, 6 + extent.height), cv::Scalar(0, 0, 0), text_size);
    }
    if (!cv::imwrite(png.string(), image)) return Internal("cannot write the PNG '" + png.string() + "'");
  } catch (const cv::Exception& e) {
    return Internal("drawing '" + png.string() + "' failed: " + e.what());
  }
  return Status::Ok();
}

}  // namespace placegraph::render
