// The byte layout of the blob columns: landmark ids as little-endian u64, scan ranges and
// qualities as little-endian f32, detections as fixed 26-byte records. Writer and reader use it.
#ifndef PLACEGRAPH_STORAGE_SQLITE_BLOB_CODEC_H_
#define PLACEGRAPH_STORAGE_SQLITE_BLOB_CODEC_H_

#include <cstdint>
#include <span>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::storage::sqlite {

// u16 class id, then f32 confidence, bbox cx, cy, w, h and bearing, all little-endian.
inline constexpr size_t kDetectionRecordBytes = 26;

// The stored bytes of `values`. On a little-endian host this is a view of the vector itself
// (no copy per row); elsewhere the bytes are swapped into *scratch and the view points there.
std::span<const uint8_t> LandmarkIdsBlob(const std::vector<uint64_t>& values,
                                         std::vector<uint8_t>* scratch);
std::span<const uint8_t> FloatsBlob(const std::vector<float>& values,
                                    std::vector<uint8_t>* scratch);

// Replace *values; kInternal when the length is not a whole number of elements.
Status DecodeLandmarkIds(std::span<const uint8_t> blob, std::vector<uint64_t>* values);
Status DecodeFloats(std::span<const uint8_t> blob, std::vector<float>* values);

// Replaces *blob (its capacity is reused across rows).
void EncodeDetections(const std::vector<core::Detection>& detections, std::vector<uint8_t>* blob);
Status DecodeDetections(std::span<const uint8_t> blob, std::vector<core::Detection>* detections);

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_BLOB_CODEC_H_
