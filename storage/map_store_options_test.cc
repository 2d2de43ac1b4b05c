#include <gtest/gtest.h>

#include "storage/map_store_interface.h"

namespace placegraph::storage {
namespace {

MapStoreOptions ValidOptions() {
  MapStoreOptions options;
  options.path = "/tmp/unused.db";
  return options;
}

TEST(MapStoreOptions, DefaultsWithAPathAreValid) { EXPECT_TRUE(ValidOptions().Validate().ok()); }

TEST(MapStoreOptions, EmptyPathNamesThePath) {
  Status status = MapStoreOptions{}.Validate();
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(status.message().find("path"), std::string::npos) << status.message();
}

TEST(MapStoreOptions, ZeroBatchSizeIsRefused) {
  MapStoreOptions options = ValidOptions();
  options.max_batch_samples = 0;
  Status status = options.Validate();
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(status.message().find("max_batch_samples must be at least 1"), std::string::npos)
      << status.message();
}

TEST(MapStoreOptions, NegativeDelayIsRefused) {
  MapStoreOptions options = ValidOptions();
  options.max_batch_delay = std::chrono::milliseconds(-1);
  Status status = options.Validate();
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(status.message().find("max_batch_delay"), std::string::npos) << status.message();
}

TEST(MapStoreOptions, ZeroDelayIsAllowed) {
  MapStoreOptions options = ValidOptions();
  options.max_batch_delay = std::chrono::milliseconds(0);
  EXPECT_TRUE(options.Validate().ok());
}

TEST(MapStoreOptions, DelayAboveAMinuteNamesTheRange) {
  MapStoreOptions options = ValidOptions();
  options.max_batch_delay = std::chrono::milliseconds(60'001);
  EXPECT_EQ(options.Validate().message(), "max_batch_delay must be between 0 and 60000 ms, got 60001");
}

TEST(MapStoreOptions, QueueSmallerThanABatchNamesBothSizes) {
  MapStoreOptions options = ValidOptions();
  options.max_batch_samples = 500;
  options.max_queue_samples = 100;
  Status status = options.Validate();
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(status.message(), "max_queue_samples (100) must be at least max_batch_samples (500)");
}

}  // namespace
}  // namespace placegraph::storage
