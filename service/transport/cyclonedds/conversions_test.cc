// What only the Cyclone C-type copies do: lend core buffers instead of copying, and read a peer's
// unterminated string no further than its array. Round trips of every type run in testing/.
#include "service/transport/cyclonedds/conversions.h"

#include <cstring>
#include <string>

#include <gtest/gtest.h>

namespace placegraph::transport::cyclonedds {
namespace {

TEST(CycloneConversions, KeyframeLendsItsBuffersInsteadOfCopying) {
  core::Keyframe keyframe;
  keyframe.landmark_ids.assign(50, 7);
  placegraph_msg_Keyframe wire{};
  WireBuffers buffers;
  ToWire(keyframe, wire, buffers);
  EXPECT_EQ(wire.landmark_ids._buffer, keyframe.landmark_ids.data());
  EXPECT_EQ(wire.landmark_ids._length, 50u);
  EXPECT_FALSE(wire.landmark_ids._release);  // Cyclone must never free it
}

TEST(CycloneConversions, AnUnterminatedStringIsReadToTheEndOfItsArrayOnly) {
  placegraph_msg_Ack wire{};
  std::memset(wire.robot_id, 'r', sizeof(wire.robot_id));  // no NUL anywhere
  core::Ack ack;
  FromWire(wire, ack);
  EXPECT_EQ(ack.robot_id, std::string(65, 'r'));
}

TEST(CycloneConversions, AnIdLongerThanItsArrayIsCutInsteadOfOverrunningIt) {
  core::Ack ack;
  ack.robot_id = std::string(100, 'r');  // DdsTransport refuses it before; the copy stays safe
  placegraph_msg_Ack wire{};
  WireBuffers buffers;
  ToWire(ack, wire, buffers);
  EXPECT_EQ(std::string(wire.robot_id), std::string(64, 'r'));
}

}  // namespace
}  // namespace placegraph::transport::cyclonedds
