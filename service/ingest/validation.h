// Stateless checks of one robot sample against the rules every stored sample obeys.
// IngestPipeline calls these first; the stateful rules (unknown map, id order) live there.
#ifndef PLACEGRAPH_SERVICE_INGEST_VALIDATION_H_
#define PLACEGRAPH_SERVICE_INGEST_VALIDATION_H_

#include <cstddef>
#include <optional>
#include <string>

#include "service/core/ingest_messages.h"
#include "service/core/service_messages.h"
#include "service/core/status.h"

namespace placegraph::ingest {

struct ValidationOptions {
  size_t max_id_length = 64;            // robot and map ids: 1..64 characters (IDL string<64>)
  double quaternion_tolerance = 1e-3;   // | |q| - 1 | allowed
  // |x|, |y|, |z| allowed: a map is a building, so beyond this the pose is garbage (and the
  // segmenter's integer grid cells could not hold it).
  double max_abs_position_m = 1e6;
  size_t max_landmarks = 100000;        // landmark ids per keyframe
  size_t max_detections = 1000;         // detections per keyframe
  size_t class_count = 80;              // detector's class list size (COCO 80)
  size_t max_scan_beams = 4096;         // beams per scan (IDL bound)
  Status Validate() const;
};

// Why a sample is refused: the wire reason and a sentence for a person.
struct Rejection {
  core::RejectReason reason = core::RejectReason::kNone;
  std::string message;
};

// Each returns the first broken rule, or nullopt when the sample passes.
std::optional<Rejection> ValidateKeyframe(const core::Keyframe& keyframe,
                                          const ValidationOptions& options);
std::optional<Rejection> ValidateDetections(const core::DetectionSet& detections,
                                            const ValidationOptions& options);
std::optional<Rejection> ValidateScan(const core::Scan& scan, const ValidationOptions& options);
std::optional<Rejection> ValidateLoopClosure(const core::LoopClosure& loop_closure,
                                             const ValidationOptions& options);
// `categories`: the length of the vector's map's category list (bad_category_vector names the rule).
std::optional<Rejection> ValidateCategoryVector(const core::CategoryVector& vector, size_t categories,
                                                const ValidationOptions& options);

// Shared by all four: 1..max_id_length bytes of well-formed UTF-8 with no control or formatting
// character (core::IsControlCodePoint) and no space at either end.
std::optional<Rejection> ValidateIds(const std::string& map_id, const std::string& robot_id,
                                     const ValidationOptions& options);
// Finite values and a unit quaternion within tolerance.
std::optional<Rejection> ValidatePose(const core::Pose& pose, const ValidationOptions& options);

}  // namespace placegraph::ingest

#endif  // PLACEGRAPH_SERVICE_INGEST_VALIDATION_H_
