// Test inputs for the storage tests: a temporary folder removed on exit and keyframes shaped
// like the ones robots send. Included by the *_test.cc files of storage/ only.
#ifndef PLACEGRAPH_STORAGE_SQLITE_STORE_TEST_DATA_H_
#define PLACEGRAPH_STORAGE_SQLITE_STORE_TEST_DATA_H_

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "service/core/ingest_messages.h"
#include "storage/map_store_interface.h"
#include "tests/testing/keyframe_factory.h"

namespace placegraph::storage::sqlite {

class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "placegraph-storage-XXXXXX");
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline MapStoreOptions OptionsFor(const std::string& path) {
  MapStoreOptions options;
  options.path = path;
  return options;
}

// The integration tests' keyframe (a robot on a straight line, `landmarks` ids) with what the
// store must also keep intact: one 32-byte descriptor per landmark and a varied tracking state.
inline core::Keyframe MakeKeyframe(const std::string& map_id, const std::string& robot_id,
                                   uint64_t id, size_t landmarks = 200) {
  core::Keyframe keyframe = testing::MakeKeyframe(map_id, robot_id, id, landmarks);
  keyframe.tracking = id % 7 == 0 ? core::TrackingState::kRelocalized : core::TrackingState::kOk;
  keyframe.descriptors.resize(landmarks * core::kDescriptorBytes);
  for (size_t i = 0; i < keyframe.descriptors.size(); ++i) {
    keyframe.descriptors[i] = static_cast<uint8_t>(id * 31 + i);
  }
  return keyframe;
}

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_STORE_TEST_DATA_H_
