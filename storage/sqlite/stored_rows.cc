#include "storage/sqlite/stored_rows.h"

#include "storage/sqlite/blob_codec.h"

namespace placegraph::storage::sqlite {

// Columns x, y, z, qw, qx, qy, qz starting at `first`.
core::Pose PoseAt(const Statement& row, int first) {
  core::Pose pose;
  pose.translation = {row.ColumnDouble(first), row.ColumnDouble(first + 1),
                      row.ColumnDouble(first + 2)};
  pose.rotation = Eigen::Quaterniond(row.ColumnDouble(first + 3), row.ColumnDouble(first + 4),
                                     row.ColumnDouble(first + 5), row.ColumnDouble(first + 6));
  return pose;
}

// One row of load_scan_.
Status DecodeScan(const Statement& row, const std::string& map_id, core::Scan& s) {
  s.map_id = map_id;
  s.robot_id = row.ColumnText(0);
  s.scan_id = row.ColumnUint64(1);
  s.keyframe_id = row.ColumnUint64(2);
  s.stamp_ns = row.ColumnInt64(3);
  s.pose = PoseAt(row, 4);
  s.angle_min_rad = static_cast<float>(row.ColumnDouble(11));
  s.angle_increment_rad = static_cast<float>(row.ColumnDouble(12));
  s.range_max_m = static_cast<float>(row.ColumnDouble(13));
  if (Status d = DecodeFloats(row.ColumnBlob(14), &s.ranges_m); !d.ok()) return d;
  return DecodeFloats(row.ColumnBlob(15), &s.qualities);
}

// One row of load_keyframes_ / load_keyframe_.
Status DecodeKeyframe(const Statement& row, const std::string& map_id, core::Keyframe& keyframe) {
  keyframe.map_id = map_id;
  keyframe.robot_id = row.ColumnText(0);
  keyframe.keyframe_id = row.ColumnUint64(1);
  keyframe.stamp_ns = row.ColumnInt64(2);
  keyframe.pose = PoseAt(row, 3);
  keyframe.tracking = static_cast<core::TrackingState>(row.ColumnInt64(10));
  const std::span<const uint8_t> descriptors = row.ColumnBlob(12);
  keyframe.descriptors.assign(descriptors.begin(), descriptors.end());
  return DecodeLandmarkIds(row.ColumnBlob(11), &keyframe.landmark_ids);
}

// One row of load_keyframe_detections_.
Status DecodeDetectionSet(const Statement& row, const std::string& map_id, core::DetectionSet& d) {
  d.map_id = map_id;
  d.robot_id = row.ColumnText(0);
  d.keyframe_id = row.ColumnUint64(1);
  d.stamp_ns = row.ColumnInt64(2);
  return DecodeDetections(row.ColumnBlob(3), &d.detections);
}

// One row of load_category_vector_.
Status DecodeCategoryVector(const Statement& row, const std::string& map_id, core::CategoryVector& v) {
  v.map_id = map_id;
  v.robot_id = row.ColumnText(0);
  v.keyframe_id = row.ColumnUint64(1);
  v.stamp_ns = row.ColumnInt64(2);
  return DecodeFloats(row.ColumnBlob(3), &v.probabilities);
}

// One row of load_loop_closure_.
Status DecodeLoopClosure(const Statement& row, const std::string& map_id, core::LoopClosure& c) {
  c.map_id = map_id;
  c.robot_id = row.ColumnText(0);
  c.keyframe_id = row.ColumnUint64(1);
  c.matched_robot_id = row.ColumnText(2);
  c.matched_keyframe_id = row.ColumnUint64(3);
  c.relative_pose = PoseAt(row, 4);
  c.score = static_cast<float>(row.ColumnDouble(11));
  return Status::Ok();
}

}  // namespace placegraph::storage::sqlite
