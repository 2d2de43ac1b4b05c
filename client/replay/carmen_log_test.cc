#include "client/replay/carmen_log.h"

#include <unistd.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace placegraph::replay {
namespace {

// A FLASER line with `n` beams all reading `range`, at pose (x, y, theta).
std::string Flaser(int n, const std::string& range, double x, double y, double theta, double t) {
  std::string line = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) line += " " + range;
  char tail[160];
  std::snprintf(tail, sizeof(tail), " %g %g %g %g %g %g %g pippo %g", x, y, theta, x, y, theta, t, t);
  return line + tail;
}

std::filesystem::path TempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
}

TEST(CarmenLog, ReadsFlaserRangesPoseAndTimestamp) {
  const CarmenLog log = ParseCarmenLog(Flaser(3, "1.5", 2.0, -1.0, 0.25, 32.5) + "\n");
  ASSERT_EQ(log.scans.size(), 1u);
  const CarmenScan& s = log.scans[0];
  EXPECT_EQ(s.line, 1u);
  EXPECT_FALSE(s.robot_laser);
  EXPECT_EQ(s.ranges_m, (std::vector<float>{1.5f, 1.5f, 1.5f}));
  EXPECT_DOUBLE_EQ(s.x, 2.0);
  EXPECT_DOUBLE_EQ(s.y, -1.0);
  EXPECT_DOUBLE_EQ(s.theta, 0.25);
  EXPECT_DOUBLE_EQ(s.timestamp_s, 32.5);
  EXPECT_TRUE(log.errors.empty());
}

TEST(CarmenLog, KeepsParamsAndIgnoresOtherMessages) {
  const CarmenLog log = ParseCarmenLog(
      "# message formats defined: PARAM SYNC ODOM FLASER\n"
      "PARAM laser_front_laser_resolution 0.5 1071078718.46 merci 1071078718.46\n"
      "ODOM 0.1 0.2 0.3 0 0 0 1.0 pippo 1.0\n"
      "NEFF 30\n"
      "\n" +
      Flaser(2, "3", 0, 0, 0, 1.0) + "\n");
  EXPECT_EQ(log.lines, 6u);
  EXPECT_EQ(log.ignored_lines, 4u);
  EXPECT_EQ(log.scans.size(), 1u);
  EXPECT_EQ(log.scans[0].line, 6u);
  EXPECT_DOUBLE_EQ(log.NumericParam("laser_front_laser_resolution", 0.0), 0.5);
  EXPECT_DOUBLE_EQ(log.NumericParam("robot_front_laser_max", 80.0), 80.0);
}

TEST(CarmenLog, BadLinesAreCountedWithTheirNumberAndTheRestIsRead) {
  const std::string good = Flaser(4, "2", 1, 1, 0, 5.0);
  const CarmenLog log = ParseCarmenLog(good + "\n" +
                                       "FLASER 4 1 2 3\n" +                    // cut short
                                       Flaser(4, "nan", 0, 0, 0, 1) + "\n" +   // NaN range
                                       Flaser(4, "-1", 0, 0, 0, 1) + "\n" +    // negative range
                                       Flaser(4, "2", 0, 0, 0, 1).replace(7, 1, "x") + "\n" +  // count 'x'
                                       "FLASER 2 1 1 0 zero 0 0 0 0 0\n" +     // pose not a number
                                       "PARAM lonely\n" + good + "\n");
  EXPECT_EQ(log.scans.size(), 2u);
  EXPECT_EQ(log.scans[1].line, 8u);
  ASSERT_EQ(log.errors.size(), 6u);
  EXPECT_EQ(log.errors[0].line, 2u);
  EXPECT_NE(log.errors[0].message.find("4 beams (ranges, pose, odometry) need 12 fields, got 5"), std::string::npos)
      << log.errors[0].message;
  EXPECT_EQ(log.errors[1].line, 3u);
  EXPECT_NE(log.errors[1].message.find("beam 0 reads 'nan'"), std::string::npos) << log.errors[1].message;
  EXPECT_NE(log.errors[2].message.find("beam 0 reads '-1'"), std::string::npos) << log.errors[2].message;
  EXPECT_NE(log.errors[3].message.find("beam count 'x'"), std::string::npos) << log.errors[3].message;
  EXPECT_NE(log.errors[4].message.find("y 'zero' is not a finite number"), std::string::npos) << log.errors[4].message;
  EXPECT_EQ(log.errors[5].line, 7u);
  EXPECT_NE(log.errors[5].message.find("PARAM"), std::string::npos);
}

TEST(CarmenLog, ABeamCountAboveTheWireBoundIsABadLine) {
  const CarmenLog log = ParseCarmenLog("FLASER 5000 1 2 3\n");
  ASSERT_EQ(log.errors.size(), 1u);
  EXPECT_NE(log.errors[0].message.find("5000 is above 4096"), std::string::npos) << log.errors[0].message;
}

TEST(CarmenLog, ReadsRobotLaserWithItsStatedGeometryAndLaserPose) {
  // type start fov res max acc mode n r.. k m.. laser(x y t) robot(x y t) tv rv fwd side turn ts host ts
  const CarmenLog log = ParseCarmenLog(
      "ROBOTLASER1 0 -2.35 4.71 0.0065 5.6 0.01 0 3 1 2 3 2 7 8 "
      "1.1 2.2 0.3 1.0 2.0 0.3 0 0 0.5 0.2 1 1134863807.5 b21 1134863807.5\n");
  ASSERT_TRUE(log.errors.empty()) << log.errors[0].message;
  ASSERT_EQ(log.scans.size(), 1u);
  const CarmenScan& s = log.scans[0];
  EXPECT_TRUE(s.robot_laser);
  EXPECT_DOUBLE_EQ(s.stated.start_angle_rad, -2.35);
  EXPECT_DOUBLE_EQ(s.stated.fov_rad, 4.71);
  EXPECT_DOUBLE_EQ(s.stated.resolution_rad, 0.0065);
  EXPECT_DOUBLE_EQ(s.stated.max_range_m, 5.6);
  EXPECT_EQ(s.ranges_m, (std::vector<float>{1.f, 2.f, 3.f}));
  EXPECT_DOUBLE_EQ(s.x, 1.1);  // the laser's pose, not the robot's
  EXPECT_DOUBLE_EQ(s.theta, 0.3);
  EXPECT_DOUBLE_EQ(s.timestamp_s, 1134863807.5);
}

TEST(ReadCarmenLog, ReadsAGzippedLog) {
  const std::filesystem::path path = TempFile("carmen-log.gz");
  gzFile out = gzopen(path.c_str(), "wb");
  ASSERT_NE(out, nullptr);
  std::string text = "PARAM robot_front_laser_max 50 0 nohost 0\n";
  for (int i = 0; i < 300; ++i) text += Flaser(180, "1.25", 0.1 * i, 0, 0, i) + "\n";
  text += "FLASER 2 1\n" + Flaser(180, "1.25", 99, 0, 0, 999);  // a bad line, then one with no newline
  ASSERT_EQ(gzwrite(out, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
  gzclose(out);

  Result<CarmenLog> log = ReadCarmenLog(path);
  ASSERT_TRUE(log.ok()) << log.status().ToString();
  EXPECT_EQ(log->lines, 303u);
  EXPECT_EQ(log->scans.size(), 301u);
  EXPECT_EQ(log->scans.back().ranges_m.size(), 180u);
  EXPECT_DOUBLE_EQ(log->scans.back().x, 99.0);
  ASSERT_EQ(log->errors.size(), 1u);
  EXPECT_EQ(log->errors[0].line, 302u);
  EXPECT_DOUBLE_EQ(log->NumericParam("robot_front_laser_max", 0.0), 50.0);
  std::filesystem::remove(path);
}

TEST(ReadCarmenLog, ACutGzipStreamIsAnError) {
  const std::filesystem::path path = TempFile("carmen-cut.gz");
  gzFile out = gzopen(path.c_str(), "wb");
  ASSERT_NE(out, nullptr);
  std::string text;
  for (int i = 0; i < 2000; ++i) text += Flaser(180, std::to_string(1.0 + 0.001 * i), i, 0, 0, i) + "\n";
  gzwrite(out, text.data(), static_cast<unsigned>(text.size()));
  gzclose(out);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);

  Result<CarmenLog> log = ReadCarmenLog(path);
  ASSERT_FALSE(log.ok());
  EXPECT_EQ(log.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(log.status().message().find("after line"), std::string::npos) << log.status().message();
  std::filesystem::remove(path);
}

TEST(ReadCarmenLog, AMissingFileIsNotFound) {
  Result<CarmenLog> log = ReadCarmenLog("/nonexistent/intel.log.gz");
  ASSERT_FALSE(log.ok());
  EXPECT_EQ(log.status().code(), ErrorCode::kNotFound);
}

}  // namespace
}  // namespace placegraph::replay
