#include "service/transport/cyclonedds/deserialization_log.h"

#include <gtest/gtest.h>

namespace placegraph::transport::cyclonedds {
namespace {

TEST(ParseDeserializationFailure, ReadsWriterTopicAndReason) {
  auto failure = ParseDeserializationFailure(
      "1766370000.123456 [0] recvUC: data(application, vendor 1.15): 1102c3a3:5f1d0000:1000000:"
      "102 #5: deserialization placegraph/v1/keyframes/placegraph::msg::Keyframe failed (for "
      "reasons unknown)\n");
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->writer, "1102c3a35f1d00000100000000000102");
  EXPECT_EQ(failure->topic_name, "placegraph/v1/keyframes");
  EXPECT_EQ(failure->why, "Cyclone could not decode it (for reasons unknown)");
}

TEST(ParseDeserializationFailure, IgnoresOtherLines) {
  EXPECT_FALSE(ParseDeserializationFailure("1766370000.1 [0] main: some other warning\n"));
  EXPECT_FALSE(ParseDeserializationFailure("local: deserialization a/b failed in topic type conversion"));
}

}  // namespace
}  // namespace placegraph::transport::cyclonedds
