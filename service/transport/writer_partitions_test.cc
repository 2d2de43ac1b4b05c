#include "service/transport/writer_partitions.h"

#include <thread>

#include <gtest/gtest.h>

namespace placegraph::transport {
namespace {

using std::chrono::milliseconds;

TEST(WriterPartitions, FindsWhatDiscoveryRecorded) {
  WriterPartitions partitions;
  partitions.Record("01", {"robot-1"});
  EXPECT_EQ(partitions.Find("01", milliseconds(0)), std::vector<std::string>{"robot-1"});
  EXPECT_FALSE(partitions.Find("02", milliseconds(0)).has_value());
}

TEST(WriterPartitions, WaitsForALateDiscovery) {
  WriterPartitions partitions;
  std::thread discovery([&] {
    std::this_thread::sleep_for(milliseconds(20));
    partitions.Record("01", {"robot-1"});
  });
  EXPECT_EQ(partitions.Find("01", milliseconds(5000)), std::vector<std::string>{"robot-1"});
  discovery.join();
}

TEST(WriterPartitions, AForgottenWriterIsUnknown) {
  WriterPartitions partitions;
  partitions.Record("01", {"robot-1"});
  partitions.Forget("01");
  EXPECT_FALSE(partitions.Find("01", milliseconds(0)).has_value());
}

}  // namespace
}  // namespace placegraph::transport
