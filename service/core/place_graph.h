// The place layer of a map: places (rooms, corridors) with their keyframes and semantics, and
// the edges robots walked between them. Segmenters build it; the daemon stores and serves it.
#ifndef PLACEGRAPH_SERVICE_CORE_PLACE_GRAPH_H_
#define PLACEGRAPH_SERVICE_CORE_PLACE_GRAPH_H_

#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace placegraph::core {

inline constexpr int kObjectClassCount = 80;  // COCO

// A keyframe of one robot in one map.
struct KeyframeRef {
  std::string robot_id;
  uint64_t keyframe_id = 0;
  auto operator<=>(const KeyframeRef&) const = default;
};

struct Place {
  uint64_t id = 0;              // stable for clients; never reused
  uint64_t merged_into = 0;     // 0 while live; else the place that absorbed this one
  // In the order they joined: a merge appends the absorbed place's keyframes. A merged place
  // keeps its list, so a reader can tell which keyframes moved.
  std::vector<KeyframeRef> keyframes;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::AlignedBox2d extent;   // of the keyframe positions
  std::array<uint32_t, kObjectClassCount> object_counts{};  // per-class counts (360ST Fig. 7-8)
  // Per class, how many of its keyframes saw it: a class seen once may be a false detection or a
  // glimpse through a door (the category guess weighs it so).
  std::array<uint32_t, kObjectClassCount> object_sightings{};
  std::set<std::string> robots;  // robots whose keyframes it holds
  std::string category;          // best category guess, empty when unknown
};

enum class EdgeKind : uint8_t { kWeak = 0, kStrong, kTraversed };

// Place-to-place adjacency: a robot walked from `from` to `to` (stored with from < to).
struct PlaceEdge {
  uint64_t id = 0;
  uint64_t from = 0;
  uint64_t to = 0;
  EdgeKind kind = EdgeKind::kTraversed;
  double length_m = 0.0;       // centroid to centroid
  uint32_t traversals = 0;
  bool blocked = false;
};

// What one input changed, for persistence and map events.
struct PlaceChange {
  enum class Kind : uint8_t {
    kPlaceCreated, kPlaceUpdated, kPlaceMerged, kEdgeCreated, kEdgeUpdated,
    kKeyframeAssigned,  // an earlier keyframe moved to place `id` (local consistency filtering)
    kEdgeRemoved,       // edge `id` is gone: a merge made it a loop or a twin of another edge
  };
  Kind kind = Kind::kPlaceUpdated;
  uint64_t id = 0;             // place or edge id
  uint64_t merged_into = 0;    // for kPlaceMerged
  KeyframeRef keyframe;        // for kKeyframeAssigned
};

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_PLACE_GRAPH_H_
