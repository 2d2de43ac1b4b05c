// Stored inputs decoded from the rows of the read queries that select them (their column order is
// the one each function names): shared by the map reader and the rebuild reader.
#ifndef PLACEGRAPH_STORAGE_SQLITE_STORED_ROWS_H_
#define PLACEGRAPH_STORAGE_SQLITE_STORED_ROWS_H_

#include <string>

#include "service/core/ingest_messages.h"
#include "service/core/pose.h"
#include "service/core/status.h"
#include "storage/sqlite/sqlite_statement.h"

namespace placegraph::storage::sqlite {

// Columns x, y, z, qw, qx, qy, qz starting at `first`.
core::Pose PoseAt(const Statement& row, int first);
// robot_id, scan_id, keyframe_id, stamp_ns, pose (7), angle_min, angle_increment, range_max,
// ranges, qualities.
Status DecodeScan(const Statement& row, const std::string& map_id, core::Scan& s);
// robot_id, keyframe_id, stamp_ns, pose (7), tracking, landmark_ids, descriptors.
Status DecodeKeyframe(const Statement& row, const std::string& map_id, core::Keyframe& keyframe);
// robot_id, keyframe_id, stamp_ns, detections.
Status DecodeDetectionSet(const Statement& row, const std::string& map_id, core::DetectionSet& d);
// robot_id, keyframe_id, category_stamp_ns, category_vector.
Status DecodeCategoryVector(const Statement& row, const std::string& map_id, core::CategoryVector& v);
// robot_id, keyframe_id, matched_robot_id, matched_keyframe_id, relative pose (7), score.
Status DecodeLoopClosure(const Statement& row, const std::string& map_id, core::LoopClosure& c);

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_STORED_ROWS_H_
