#include "storage/sqlite/blob_codec.h"

#include <bit>
#include <cstring>
#include <string>
#include <type_traits>

namespace placegraph::storage::sqlite {
namespace {

template <size_t N>
using UnsignedOfSize =
    std::conditional_t<N == 2, uint16_t, std::conditional_t<N == 4, uint32_t, uint64_t>>;

template <typename T>
void StoreLittleEndian(T value, uint8_t* out) {
  auto bits = std::bit_cast<UnsignedOfSize<sizeof(T)>>(value);
  for (size_t i = 0; i < sizeof(T); ++i) out[i] = static_cast<uint8_t>(bits >> (8 * i));
}

template <typename T>
T LoadLittleEndian(const uint8_t* in) {
  UnsignedOfSize<sizeof(T)> bits = 0;
  for (size_t i = 0; i < sizeof(T); ++i) {
    bits |= static_cast<UnsignedOfSize<sizeof(T)>>(in[i]) << (8 * i);
  }
  return std::bit_cast<T>(bits);
}

template <typename T>
std::span<const uint8_t> ArrayBlob(const std::vector<T>& values, std::vector<uint8_t>* scratch) {
  if constexpr (std::endian::native == std::endian::little) {
    return {reinterpret_cast<const uint8_t*>(values.data()), values.size() * sizeof(T)};
  } else {
    scratch->resize(values.size() * sizeof(T));
    for (size_t i = 0; i < values.size(); ++i) {
      StoreLittleEndian(values[i], scratch->data() + i * sizeof(T));
    }
    return *scratch;
  }
}

template <typename T>
Status DecodeArray(std::span<const uint8_t> blob, const char* what, std::vector<T>* values) {
  if (blob.size() % sizeof(T) != 0) {
    return Internal(std::string("corrupt ") + what + " blob: " + std::to_string(blob.size()) +
                    " bytes is not a multiple of " + std::to_string(sizeof(T)));
  }
  values->resize(blob.size() / sizeof(T));
  if constexpr (std::endian::native == std::endian::little) {
    if (!blob.empty()) std::memcpy(values->data(), blob.data(), blob.size());
  } else {
    for (size_t i = 0; i < values->size(); ++i) {
      (*values)[i] = LoadLittleEndian<T>(blob.data() + i * sizeof(T));
    }
  }
  return Status::Ok();
}

}  // namespace

std::span<const uint8_t> LandmarkIdsBlob(const std::vector<uint64_t>& values,
                                         std::vector<uint8_t>* scratch) {
  return ArrayBlob(values, scratch);
}

std::span<const uint8_t> FloatsBlob(const std::vector<float>& values,
                                    std::vector<uint8_t>* scratch) {
  return ArrayBlob(values, scratch);
}

Status DecodeLandmarkIds(std::span<const uint8_t> blob, std::vector<uint64_t>* values) {
  return DecodeArray(blob, "landmark_ids", values);
}

Status DecodeFloats(std::span<const uint8_t> blob, std::vector<float>* values) {
  return DecodeArray(blob, "float array", values);
}

void EncodeDetections(const std::vector<core::Detection>& detections, std::vector<uint8_t>* blob) {
  blob->resize(detections.size() * kDetectionRecordBytes);
  uint8_t* out = blob->data();
  for (const core::Detection& d : detections) {
    StoreLittleEndian(d.class_id, out);
    const float fields[] = {d.confidence, d.bbox_cx, d.bbox_cy, d.bbox_w, d.bbox_h, d.bearing_rad};
    for (size_t i = 0; i < std::size(fields); ++i) StoreLittleEndian(fields[i], out + 2 + 4 * i);
    out += kDetectionRecordBytes;
  }
}

Status DecodeDetections(std::span<const uint8_t> blob, std::vector<core::Detection>* detections) {
  if (blob.size() % kDetectionRecordBytes != 0) {
    return Internal("corrupt detections blob: " + std::to_string(blob.size()) +
                    " bytes is not a multiple of " + std::to_string(kDetectionRecordBytes));
  }
  detections->resize(blob.size() / kDetectionRecordBytes);
  const uint8_t* in = blob.data();
  for (core::Detection& d : *detections) {
    d.class_id = LoadLittleEndian<uint16_t>(in);
    float* fields[] = {&d.confidence, &d.bbox_cx, &d.bbox_cy, &d.bbox_w, &d.bbox_h, &d.bearing_rad};
    for (size_t i = 0; i < std::size(fields); ++i)
      *fields[i] = LoadLittleEndian<float>(in + 2 + 4 * i);
    in += kDetectionRecordBytes;
  }
  return Status::Ok();
}

}  // namespace placegraph::storage::sqlite
