#include "service/transport/writer_directory.h"

#include <gtest/gtest.h>

namespace placegraph::transport {
namespace {

TEST(WriterDirectory, FindsTheRobotAWriterLastAnnounced) {
  WriterDirectory directory;
  directory.Record("01", "floor-1", "r1");
  directory.Record("01", "floor-2", "r1");
  EXPECT_EQ(directory.Find("01"), std::make_pair(std::string("floor-2"), std::string("r1")));
  EXPECT_EQ(directory.Find("02"), std::make_pair(std::string(), std::string()));
}

TEST(WriterDirectory, IdsThatCannotTravelNameNoRobot) {
  WriterDirectory directory;
  directory.Record("01", "floor-1", std::string(65, 'r'));
  directory.Record("02", "floor-1", std::string("r\0x", 3));
  EXPECT_TRUE(directory.Find("01").second.empty());
  EXPECT_TRUE(directory.Find("02").second.empty());
}

TEST(WriterDirectory, ForgetsTheLeastRecentlyHeardWriterAtTheBound) {
  WriterDirectory directory;
  for (size_t i = 0; i < WriterDirectory::kMaxWriters; ++i) {
    directory.Record("w" + std::to_string(i), "m", "r" + std::to_string(i));
  }
  directory.Record("w0", "m", "r0");  // heard again: w1 is now the oldest
  directory.Record("new", "m", "rn");
  EXPECT_EQ(directory.Find("w0").second, "r0");
  EXPECT_TRUE(directory.Find("w1").second.empty());
  EXPECT_EQ(directory.Find("new").second, "rn");
}

}  // namespace
}  // namespace placegraph::transport
