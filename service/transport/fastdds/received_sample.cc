#include "service/transport/fastdds/received_sample.h"

namespace placegraph::transport::fastdds {
namespace {

// Plain CDR after the encapsulation header; alignment counts from the end of that header.
class CdrPrefix {
 public:
  CdrPrefix(const unsigned char* data, size_t size) : data_(data), size_(size) {}

  bool Start(std::string* fault) {
    if (size_ < 4) return Fail(fault, "sample shorter than its encapsulation header");
    if (data_[0] != 0 || data_[1] > 1) return Fail(fault, "not plain CDR");
    little_endian_ = data_[1] == 1;
    position_ = 4;
    return true;
  }

  bool String(std::string* out, std::string* fault) {
    uint32_t length = 0;
    if (!U32(&length)) return Fail(fault, "string length runs past the sample");
    if (length == 0) return Fail(fault, "string of length 0 (CDR strings hold their NUL)");
    if (length > size_ - position_) return Fail(fault, "string runs past the sample");
    if (data_[position_ + length - 1] != 0) return Fail(fault, "string without its closing NUL");
    out->assign(reinterpret_cast<const char*>(data_ + position_), length - 1);
    position_ += length;
    return true;
  }

  bool SkipU64(std::string* fault) {
    Align(8);
    if (size_ - position_ < 8) return Fail(fault, "sample ends inside a number");
    position_ += 8;
    return true;
  }

 private:
  static bool Fail(std::string* fault, const char* why) {
    *fault = why;
    return false;
  }
  void Align(size_t n) {
    const size_t offset = position_ - 4;
    position_ = 4 + (offset + n - 1) / n * n;
    if (position_ > size_) position_ = size_;
  }
  bool U32(uint32_t* value) {
    Align(4);
    if (size_ - position_ < 4) return false;
    const unsigned char* b = data_ + position_;
    *value = little_endian_ ? (b[0] | b[1] << 8 | b[2] << 16 | static_cast<uint32_t>(b[3]) << 24)
                            : (static_cast<uint32_t>(b[0]) << 24 | b[1] << 16 | b[2] << 8 | b[3]);
    position_ += 4;
    return true;
  }

  const unsigned char* const data_;
  const size_t size_;
  size_t position_ = 0;
  bool little_endian_ = true;
};

}  // namespace

bool ReadIdFields(const unsigned char* data, size_t size, IdLayout layout,
                  std::vector<std::string>* ids, std::string* fault) {
  CdrPrefix cdr(data, size);
  ids->assign(layout == IdLayout::kLoopClosure ? 3 : 2, std::string());
  if (!cdr.Start(fault) || !cdr.String(&(*ids)[0], fault) || !cdr.String(&(*ids)[1], fault)) {
    return false;
  }
  if (layout == IdLayout::kLoopClosure) {
    return cdr.SkipU64(fault) && cdr.String(&(*ids)[2], fault);
  }
  return true;
}

template <typename Core>
void RestoreMapAndRobot(const std::vector<std::string>& ids, Core& out) {
  if (ids.size() < 2) return;
  out.map_id = ids[0];
  out.robot_id = ids[1];
}

void RestoreIds(const std::vector<std::string>& ids, core::Keyframe& out) { RestoreMapAndRobot(ids, out); }
void RestoreIds(const std::vector<std::string>& ids, core::DetectionSet& out) { RestoreMapAndRobot(ids, out); }
void RestoreIds(const std::vector<std::string>& ids, core::Scan& out) { RestoreMapAndRobot(ids, out); }
void RestoreIds(const std::vector<std::string>& ids, core::EdgeStateReport& out) { RestoreMapAndRobot(ids, out); }
void RestoreIds(const std::vector<std::string>& ids, core::CategoryVector& out) { RestoreMapAndRobot(ids, out); }
void RestoreIds(const std::vector<std::string>& ids, core::LoopClosure& out) {
  RestoreMapAndRobot(ids, out);
  if (ids.size() == 3) out.matched_robot_id = ids[2];
}

}  // namespace placegraph::transport::fastdds
