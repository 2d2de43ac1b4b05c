#include "storage/sqlite/blob_codec.h"

#include <gtest/gtest.h>

#include <limits>

namespace placegraph::storage::sqlite {
namespace {

TEST(BlobCodec, LandmarkIdsAreLittleEndianU64) {
  std::vector<uint8_t> scratch;
  const std::vector<uint64_t> ids = {0x0102030405060708ull, 1};
  std::span<const uint8_t> blob = LandmarkIdsBlob(ids, &scratch);
  const std::vector<uint8_t> expected = {8, 7, 6, 5, 4, 3, 2, 1, 1, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(std::vector<uint8_t>(blob.begin(), blob.end()), expected);
}

TEST(BlobCodec, LandmarkIdsRoundTrip) {
  std::vector<uint8_t> scratch;
  const std::vector<uint64_t> ids = {0, 42, std::numeric_limits<uint64_t>::max(), 1ull << 63};
  std::span<const uint8_t> blob = LandmarkIdsBlob(ids, &scratch);
  std::vector<uint64_t> decoded = {7, 7, 7, 7, 7, 7, 7};  // replaced, not appended to
  ASSERT_TRUE(DecodeLandmarkIds(blob, &decoded).ok());
  EXPECT_EQ(decoded, ids);
}

TEST(BlobCodec, EmptyLandmarkIdsGiveAnEmptyBlob) {
  std::vector<uint8_t> scratch;
  EXPECT_TRUE(LandmarkIdsBlob({}, &scratch).empty());
  std::vector<uint64_t> decoded = {1};
  ASSERT_TRUE(DecodeLandmarkIds({}, &decoded).ok());
  EXPECT_TRUE(decoded.empty());
}

TEST(BlobCodec, TruncatedLandmarkIdsAreRefused) {
  const std::vector<uint8_t> blob(12, 0);
  std::vector<uint64_t> decoded;
  Status status = DecodeLandmarkIds(blob, &decoded);
  EXPECT_EQ(status.code(), ErrorCode::kInternal);
  EXPECT_NE(status.message().find("landmark_ids"), std::string::npos) << status.message();
}

TEST(BlobCodec, FloatsRoundTrip) {
  std::vector<uint8_t> scratch;
  const std::vector<float> ranges = {0.f, 1.5f, -2.25f, std::numeric_limits<float>::infinity()};
  std::span<const uint8_t> blob = FloatsBlob(ranges, &scratch);
  EXPECT_EQ(blob.size(), 16u);
  std::vector<float> decoded;
  ASSERT_TRUE(DecodeFloats(blob, &decoded).ok());
  EXPECT_EQ(decoded, ranges);
}

TEST(BlobCodec, DetectionRecordStartsWithClassIdThenConfidence) {
  core::Detection detection;
  detection.class_id = 0x0102;
  detection.confidence = 1.0f;  // 0x3F800000
  std::vector<uint8_t> blob;
  EncodeDetections({detection}, &blob);
  ASSERT_EQ(blob.size(), kDetectionRecordBytes);
  EXPECT_EQ(blob[0], 0x02);
  EXPECT_EQ(blob[1], 0x01);
  EXPECT_EQ(blob[2], 0x00);
  EXPECT_EQ(blob[5], 0x3F);
  EXPECT_EQ(blob[4], 0x80);
}

TEST(BlobCodec, DetectionsRoundTrip) {
  std::vector<core::Detection> detections(3);
  for (size_t i = 0; i < detections.size(); ++i) {
    core::Detection& d = detections[i];
    d.class_id = static_cast<uint16_t>(10 * i + 1);
    d.confidence = 0.5f + 0.1f * i;
    d.bbox_cx = 0.1f * i;
    d.bbox_cy = 0.2f;
    d.bbox_w = 0.3f;
    d.bbox_h = 0.4f + i;
    d.bearing_rad = -0.7f * i;
  }
  std::vector<uint8_t> blob;
  EncodeDetections(detections, &blob);
  EXPECT_EQ(blob.size(), 3 * kDetectionRecordBytes);
  std::vector<core::Detection> decoded;
  ASSERT_TRUE(DecodeDetections(blob, &decoded).ok());
  ASSERT_EQ(decoded.size(), detections.size());
  for (size_t i = 0; i < detections.size(); ++i) {
    EXPECT_EQ(decoded[i].class_id, detections[i].class_id);
    EXPECT_EQ(decoded[i].confidence, detections[i].confidence);
    EXPECT_EQ(decoded[i].bbox_cx, detections[i].bbox_cx);
    EXPECT_EQ(decoded[i].bbox_cy, detections[i].bbox_cy);
    EXPECT_EQ(decoded[i].bbox_w, detections[i].bbox_w);
    EXPECT_EQ(decoded[i].bbox_h, detections[i].bbox_h);
    EXPECT_EQ(decoded[i].bearing_rad, detections[i].bearing_rad);
  }
}

TEST(BlobCodec, DetectionsOfWrongLengthAreRefused) {
  const std::vector<uint8_t> blob(kDetectionRecordBytes + 1, 0);
  std::vector<core::Detection> decoded;
  EXPECT_EQ(DecodeDetections(blob, &decoded).code(), ErrorCode::kInternal);
}

}  // namespace
}  // namespace placegraph::storage::sqlite
