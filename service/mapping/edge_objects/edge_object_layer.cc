#include "service/mapping/edge_objects/edge_object_layer.h"

#include <cassert>
#include <cmath>
#include <utility>

#include "service/mapping/edge_objects/gated_bearing_association.h"

namespace placegraph::mapping::edge_objects {
namespace {

// Tracks no traversal has claimed yet, kept per robot for the traversal of the edge they lie on.
constexpr size_t kMaxUnplaced = 256;

}  // namespace

// Away from the edge's reference junction (+1) or towards it, as the edge's ends are now.
int8_t EdgeObjectLayer::SignOf(const Pass& pass, const EdgeGeometry& edge) {
  return pass.from_junction == edge.to_id ? -1 : 1;
}

struct EdgeObjectLayer::Robot {
  explicit Robot(const EdgeObjectOptions& options, const TrackAssociationInterface* association)
      : tracker(options, association) {}
  ObjectTracker tracker;
  std::optional<core::Keyframe> held;  // the newest keyframe, waiting for its detections
  std::vector<core::Detection> held_detections;
  uint64_t newest_keyframe = 0;
  std::deque<Pass> open;            // passes a still-open track may add to, oldest first
  std::deque<TrackedObject> unplaced;  // ended tracks no traversal has claimed yet
};

EdgeObjectLayer::EdgeObjectLayer(const EdgeObjectOptions& options, EdgeGeometryOf geometry_of,
                                 const TrackAssociationInterface* association)
    : options_(options),
      geometry_of_(std::move(geometry_of)),
      own_association_(association ? nullptr : std::make_unique<GatedBearingAssociation>(options)),
      association_(association ? association : own_association_.get()),
      store_(options) {
  assert(options_.Validate().ok());
}

EdgeObjectLayer::~EdgeObjectLayer() = default;

void EdgeObjectLayer::AddKeyframe(const core::Keyframe& keyframe) {
  auto [it, inserted] = robots_.try_emplace(keyframe.robot_id, nullptr);
  if (inserted) it->second = std::make_unique<Robot>(options_, association_);
  Robot& robot = *it->second;
  if (keyframe.keyframe_id <= robot.newest_keyframe) return;
  if (robot.held) Step(keyframe.robot_id, robot);
  robot.newest_keyframe = keyframe.keyframe_id;
  if (keyframe.tracking == core::TrackingState::kLost) return;  // its pose says nothing: a gap
  robot.held = keyframe;
  robot.held_detections.clear();
}

void EdgeObjectLayer::AddDetections(const core::DetectionSet& detections) {
  auto it = robots_.find(detections.robot_id);
  if (it == robots_.end() || !it->second->held || it->second->held->keyframe_id != detections.keyframe_id) return;
  it->second->held_detections = detections.detections;
}

void EdgeObjectLayer::Step(const std::string& robot_id, Robot& robot) {
  const core::Keyframe& k = *robot.held;
  const Eigen::Vector2d position(k.pose.translation.x(), k.pose.translation.y());
  std::vector<TrackedObject> ended = robot.tracker.AddKeyframe(k.keyframe_id, position, k.pose.yaw(), robot.held_detections);
  robot.held.reset();
  robot.held_detections.clear();
  Place(robot, std::move(ended), robot_id);
  Complete(robot, false);
}

bool EdgeObjectLayer::TryPlace(Pass& pass, const TrackedObject& object) const {
  const std::optional<EdgeGeometry> edge = geometry_of_(pass.edge_id);
  if (!edge || !AlongEdge(*edge, object.observer_position, options_.edge_margin_m)) return false;
  // Seen while travelling along the edge in the pass's direction.
  if (TravelSign(*edge, object.travel_direction) != SignOf(pass, *edge)) return false;
  if (object.position) {
    const std::optional<EdgePlacement> at = PlaceOnEdge(*edge, *object.position);
    if (at && std::abs(at->d_e_m) <= options_.max_lateral_m) pass.objects.push_back({object.class_id, *object.position});
  }
  return true;
}

void EdgeObjectLayer::Place(Robot& robot, std::vector<TrackedObject> ended, const std::string& robot_id) {
  for (TrackedObject& object : ended) {
    if (ended_sink_) ended_sink_->emplace_back(robot_id, object);
    bool placed = false;
    for (auto pass = robot.open.rbegin(); pass != robot.open.rend() && !placed; ++pass) {
      if (pass->end_keyframe >= object.first_keyframe) placed = TryPlace(*pass, object);
    }
    if (!placed && object.position) {
      robot.unplaced.push_back(std::move(object));
      if (robot.unplaced.size() > kMaxUnplaced) robot.unplaced.pop_front();
    }
  }
}

void EdgeObjectLayer::AddTraversal(const std::string& robot_id, uint64_t edge_id, uint64_t from_junction) {
  auto it = robots_.find(robot_id);
  if (it == robots_.end()) return;
  Robot& robot = *it->second;
  const std::optional<EdgeGeometry> edge = geometry_of_(edge_id);
  if (!edge) return;
  Pass pass{edge_id, from_junction, robot.newest_keyframe, {}};
  for (auto object = robot.unplaced.begin(); object != robot.unplaced.end();) {
    object = TryPlace(pass, *object) ? robot.unplaced.erase(object) : std::next(object);
  }
  // Tracks seen along the edge travelling the other way: the robot went along it that way before
  // without the junction layer counting a traversal (a dead end that became a junction only as the
  // robot turned round in it). They make a pass of their own, the older one.
  Pass before{edge_id, from_junction == edge->from_id ? edge->to_id : edge->from_id, robot.newest_keyframe, {}};
  for (auto object = robot.unplaced.begin(); object != robot.unplaced.end();) {
    object = TryPlace(before, *object) ? robot.unplaced.erase(object) : std::next(object);
  }
  if (!before.objects.empty()) robot.open.push_back(std::move(before));
  robot.open.push_back(std::move(pass));
  Complete(robot, false);
}

void EdgeObjectLayer::Complete(Robot& robot, bool all) {
  const std::optional<uint64_t> oldest_open = robot.tracker.oldest_open_keyframe();
  while (!robot.open.empty()) {
    Pass& pass = robot.open.front();
    // A track open since before the traversal may still belong to it.
    if (!all && oldest_open && *oldest_open <= pass.end_keyframe) break;
    if (std::optional<EdgeGeometry> edge = geometry_of_(pass.edge_id)) store_.AddPass(*edge, SignOf(pass, *edge), pass.objects);
    robot.open.pop_front();
  }
}

void EdgeObjectLayer::RemoveEdge(uint64_t edge_id) {
  store_.RemoveEdge(edge_id);
  for (auto& [id, robot] : robots_) {
    std::erase_if(robot->open, [&](const Pass& p) { return p.edge_id == edge_id; });
  }
}

void EdgeObjectLayer::Flush() {
  for (auto& [id, robot] : robots_) {
    if (robot->held) Step(id, *robot);
    Place(*robot, robot->tracker.Finish(), id);
    Complete(*robot, true);
  }
}

}  // namespace placegraph::mapping::edge_objects
