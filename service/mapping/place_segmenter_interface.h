// The seam between the map service and a place segmentation algorithm (360ST-Mapping by
// default, appearance-only as an option). The per-map mapping worker and placegraph-eval call it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_INTERFACE_H_
#define PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_INTERFACE_H_

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/place_graph.h"

namespace placegraph::mapping {

class PlaceSegmenterInterface {
 public:
  virtual ~PlaceSegmenterInterface() = default;

  // Adds a keyframe of one map; keyframes of one robot arrive in id order, robots interleave.
  // Returns what changed (the keyframe's place created or updated, merges, edges). A segmenter may
  // defer a keyframe's decision (360ST waits briefly for its detections): PlaceOf is nullopt until
  // then, and the call that decides it reports kKeyframeAssigned. Single-threaded: one mapping
  // worker per map calls every method.
  virtual std::vector<core::PlaceChange> AddKeyframe(const core::Keyframe& keyframe) = 0;
  // Detections of a keyframe (they may come late): updates that place's semantics and may decide
  // or re-evaluate the keyframe. Detections of a keyframe not yet added may be held until it comes;
  // those of a keyframe that will never come are ignored.
  virtual std::vector<core::PlaceChange> AddDetections(const core::DetectionSet& detections) = 0;
  // A laser scan taken at a keyframe (keyframe_id != 0), sent before or soon after it: 360ST reads
  // doorways from it. A segmenter that has no use for scans ignores them.
  virtual std::vector<core::PlaceChange> AddScan(const core::Scan& /*scan*/) { return {}; }
  // A loop closure between two added keyframes: may merge their places.
  virtual std::vector<core::PlaceChange> AddLoopClosure(const core::LoopClosure& loop_closure) = 0;
  // Decides every deferred keyframe and runs the deferred culling steps now (the worker calls it
  // when idle, eval at the end): afterwards every added keyframe that can have a place has one.
  virtual std::vector<core::PlaceChange> Flush() = 0;

  // Whether keyframe descriptors matter to it (360ST reads landmark ids only): a rebuild leaves
  // them out when they do not.
  virtual bool reads_descriptors() const { return false; }

  // The current graph. Places merged away stay listed with merged_into set.
  virtual const std::map<uint64_t, core::Place>& places() const = 0;
  virtual const std::map<uint64_t, core::PlaceEdge>& edges() const = 0;
  // The live place holding a keyframe (merges followed), nullopt when unknown.
  virtual std::optional<uint64_t> PlaceOf(const core::KeyframeRef& keyframe) const = 0;
};

}  // namespace placegraph::mapping

#endif  // PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_INTERFACE_H_
