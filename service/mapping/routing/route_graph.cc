#include "service/mapping/routing/route_graph.h"

#include <algorithm>
#include <cassert>

#include "service/core/junction_graph.h"

namespace placegraph::mapping::routing {

uint32_t RouteGraph::NodeIndex(NodeRef node) {
  auto [it, made] = node_index_.try_emplace(Key(node), static_cast<uint32_t>(nodes_.size()));
  if (made) {
    RouteNode n;
    n.ref = node;
    nodes_.push_back(n);
    runs_.push_back(Run{});
  }
  return it->second;
}

std::optional<uint32_t> RouteGraph::IndexOf(NodeRef node) const {
  auto it = node_index_.find(Key(node));
  // Key() drops an id's top bit: a request's id of 2^63 or more must not alias a stored node.
  if (it == node_index_.end() || !nodes_[it->second].live || !(nodes_[it->second].ref == node)) return std::nullopt;
  return it->second;
}

std::optional<uint32_t> RouteGraph::EdgeIndexOf(uint64_t edge_id) const {
  auto it = edge_index_.find(edge_id);
  if (it == edge_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<uint32_t> RouteGraph::CategoryIndex(const std::string& name) const {
  auto it = std::find(categories_.begin(), categories_.end(), name);
  if (name.empty() || it == categories_.end()) return std::nullopt;
  return static_cast<uint32_t>(it - categories_.begin());
}

const std::set<uint64_t>* RouteGraph::RestrictionsOf(const std::string& robot) const {
  auto it = restrictions_.find(robot);
  return it == restrictions_.end() || it->second.empty() ? nullptr : &it->second;
}

void RouteGraph::UpsertPlace(uint64_t id, const Eigen::Vector2d& centroid, const Eigen::AlignedBox2d& extent,
                             const std::string& category,
                             const std::array<uint32_t, core::kObjectClassCount>& counts) {
  const uint32_t index = NodeIndex({core::NodeKind::kPlace, id});
  RouteNode& n = nodes_[index];
  const bool was_live = n.live;
  if (!n.live) ++live_nodes_;
  n.live = true;
  n.position = centroid;
  n.extent = extent;
  NoteMoved(index);
  n.category = 0;
  if (!category.empty()) {
    auto it = std::find(categories_.begin(), categories_.end(), category);
    if (it == categories_.end()) it = categories_.insert(categories_.end(), category);
    n.category = static_cast<uint32_t>(it - categories_.begin());
  }
  n.classes = {};
  for (int c = 0; c < core::kObjectClassCount; ++c) {
    if (counts[c] > 0) n.classes[c / 64] |= uint64_t{1} << (c % 64);
  }
  if (!was_live) BecameLive(index);
}

void RouteGraph::UpsertJunction(uint64_t id, core::JunctionType type, const Eigen::Vector2d& position,
                                uint64_t place_id) {
  const uint32_t index = NodeIndex({core::NodeKind::kJunction, id});
  RouteNode& n = nodes_[index];
  const bool was_live = n.live;
  if (!n.live) ++live_nodes_;
  n.live = true;
  n.position = position;
  n.junction_type = type;
  NoteMoved(index);
  if (!was_live) BecameLive(index);
  const uint64_t link = core::kMembershipEdgeIdBase + id;
  if (place_id == 0) {
    RemoveEdge(link);
    return;
  }
  UpsertEdge({link, {core::NodeKind::kJunction, id}, {core::NodeKind::kPlace, place_id}, 0.0, false});
}

void RouteGraph::NoteMoved(uint32_t index) {
  // A moved node changes the straight distance of its edges: keep the heuristic's scale below
  // every edge's ratio.
  for (const Arc* a = ArcsBegin(index); a != ArcsEnd(index); ++a) {
    const double straight = (nodes_[index].position - nodes_[a->target].position).norm();
    if (straight > 1e-9 && nodes_[a->target].live) min_length_ratio_ = std::min(min_length_ratio_, a->length_m / straight);
  }
}

void RouteGraph::BecameLive(uint32_t index) {
  if (waiting_at_.empty()) return;
  std::vector<uint64_t> ids;
  auto [first, last] = waiting_at_.equal_range(index);
  for (auto it = first; it != last; ++it) ids.push_back(it->second);
  for (uint64_t id : ids) {
    auto it = waiting_.find(id);
    if (it == waiting_.end()) continue;
    const EdgeUpdate update = it->second;
    UpsertEdge(update);  // links when the other end is live too, else waits on it
  }
}

void RouteGraph::ForgetWaiting(uint64_t edge_id) {
  auto it = waiting_.find(edge_id);
  if (it == waiting_.end()) return;
  for (NodeRef end : {it->second.from, it->second.to}) {
    auto node = node_index_.find(Key(end));
    if (node == node_index_.end()) continue;
    auto [first, last] = waiting_at_.equal_range(node->second);
    for (auto w = first; w != last; ++w) {
      if (w->second == edge_id) {
        waiting_at_.erase(w);
        break;
      }
    }
  }
  waiting_.erase(it);
}

void RouteGraph::RemoveNode(NodeRef node) {
  auto it = node_index_.find(Key(node));
  if (it == node_index_.end()) return;
  const uint32_t index = it->second;
  std::vector<uint64_t> gone;
  for (const Arc* a = ArcsBegin(index); a != ArcsEnd(index); ++a) gone.push_back(edges_[a->edge].id);
  for (uint64_t id : gone) RemoveEdge(id);
  if (nodes_[index].live) --live_nodes_;
  nodes_[index].live = false;
}

void RouteGraph::UpsertEdge(const EdgeUpdate& update) {
  const uint32_t a = NodeIndex(update.from);
  const uint32_t b = NodeIndex(update.to);
  ForgetWaiting(update.id);
  if (!nodes_[a].live || !nodes_[b].live) {
    RemoveEdge(update.id);
    waiting_[update.id] = update;
    if (!nodes_[a].live) waiting_at_.emplace(a, update.id);
    if (!nodes_[b].live && b != a) waiting_at_.emplace(b, update.id);
    return;
  }
  auto known = edge_index_.find(update.id);
  if (known != edge_index_.end() && (edges_[known->second].a != a || edges_[known->second].b != b)) {
    RemoveEdge(update.id);  // its ends moved (a merge): link it anew
    known = edge_index_.end();
  }
  double length = update.length_m;
  const double straight = (nodes_[a].position - nodes_[b].position).norm();
  if (!(length > 0)) length = straight;
  if (!(length > 0)) length = 1e-3;
  if (straight > 1e-9) {
    min_length_ratio_ = std::min(min_length_ratio_, length / straight);
  }
  if (known != edge_index_.end()) {
    RouteEdge& e = edges_[known->second];
    if (e.blocked != update.blocked) blocked_edges_ += update.blocked ? 1 : -1;
    e.blocked = update.blocked;
    e.length_m = length;
    SetArcLength(a, known->second, length);
    SetArcLength(b, known->second, length);
    return;
  }
  uint32_t index;
  if (!free_edges_.empty()) {
    index = free_edges_.back();
    free_edges_.pop_back();
  } else {
    index = static_cast<uint32_t>(edges_.size());
    edges_.emplace_back();
  }
  edges_[index] = RouteEdge{update.id, a, b, length, update.blocked, true};
  edge_index_[update.id] = index;
  ++live_edges_;
  if (update.blocked) ++blocked_edges_;
  AddArc(a, {b, index, length});
  AddArc(b, {a, index, length});
}

void RouteGraph::RemoveEdge(uint64_t edge_id) {
  ForgetWaiting(edge_id);
  auto it = edge_index_.find(edge_id);
  if (it == edge_index_.end()) return;
  Unlink(it->second);
  edge_index_.erase(it);
}

void RouteGraph::Unlink(uint32_t index) {
  RouteEdge& e = edges_[index];
  RemoveArc(e.a, index);
  RemoveArc(e.b, index);
  if (e.blocked) --blocked_edges_;
  e.live = false;
  e.blocked = false;
  --live_edges_;
  free_edges_.push_back(index);
  CompactIfSparse();
}

bool RouteGraph::SetBlocked(uint64_t edge_id, bool blocked) {
  auto it = edge_index_.find(edge_id);
  if (it == edge_index_.end()) return false;
  RouteEdge& e = edges_[it->second];
  if (e.blocked != blocked) blocked_edges_ += blocked ? 1 : -1;
  e.blocked = blocked;
  return true;
}

void RouteGraph::SetRestrictions(const std::string& robot, std::set<uint64_t> edge_ids) {
  if (edge_ids.empty()) {
    restrictions_.erase(robot);
  } else {
    restrictions_[robot] = std::move(edge_ids);
  }
}

void RouteGraph::AddArc(uint32_t node, Arc arc) {
  Run& run = runs_[node];
  if (run.size == run.capacity) {
    // Grow by moving the run to the end with twice the room: amortised O(1) per arc, and the old
    // run becomes slack that CompactIfSparse reclaims.
    const uint32_t capacity = std::max<uint32_t>(4, run.capacity * 2);
    const uint32_t begin = static_cast<uint32_t>(arcs_.size());
    arcs_.resize(arcs_.size() + capacity);
    std::copy(arcs_.begin() + run.begin, arcs_.begin() + run.begin + run.size, arcs_.begin() + begin);
    run.begin = begin;
    run.capacity = capacity;
  }
  arcs_[run.begin + run.size++] = arc;
  ++live_arcs_;
}

void RouteGraph::RemoveArc(uint32_t node, uint32_t edge) {
  Run& run = runs_[node];
  for (uint32_t i = run.begin; i < run.begin + run.size; ++i) {
    if (arcs_[i].edge != edge) continue;
    arcs_[i] = arcs_[run.begin + run.size - 1];
    --run.size;
    --live_arcs_;
    return;
  }
}

void RouteGraph::SetArcLength(uint32_t node, uint32_t edge, double length_m) {
  const Run& run = runs_[node];
  for (uint32_t i = run.begin; i < run.begin + run.size; ++i) {
    if (arcs_[i].edge == edge) arcs_[i].length_m = length_m;
  }
}

void RouteGraph::CompactIfSparse() {
  // Once less than a quarter of the slots hold arcs: memory stays within 4x the arcs.
  if (arcs_.size() < 1024 || live_arcs_ * 4 > arcs_.size()) return;
  Compact();
}

void RouteGraph::Compact() {
  std::vector<Arc> packed;
  packed.reserve(live_arcs_ * 2);
  for (Run& run : runs_) {
    const uint32_t begin = static_cast<uint32_t>(packed.size());
    packed.insert(packed.end(), arcs_.begin() + run.begin, arcs_.begin() + run.begin + run.size);
    const uint32_t capacity = std::max<uint32_t>(run.size, run.size ? run.size + 1 : 0);
    packed.resize(begin + capacity);
    run.begin = begin;
    run.capacity = capacity;
  }
  arcs_ = std::move(packed);
}

}  // namespace placegraph::mapping::routing
