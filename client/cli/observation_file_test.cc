#include "client/cli/observation_file.h"

#include <cstdlib>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

namespace placegraph::cli {
namespace {

TEST(ParseObservation, ReadsEveryField) {
  Result<core::LocalizeRequest> r = ParseObservation(R"({
    "robot_id": "r1", "first_node_detected": true, "first_junction": "T",
    "steps": [
      {"junction": "L", "turn_deg": 90, "travelled_m": 12.5,
       "objects": [{"class": "bench", "d_n_m": 3.0, "d_e_m": -1.5}, {"class": 58, "d_n_m": 7.25}]},
      {"travelled_m": 4}
    ]})");
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->robot_id, "r1");
  EXPECT_TRUE(r->first_node_detected);
  EXPECT_EQ(r->first_junction, core::JunctionType::kT);
  ASSERT_EQ(r->steps.size(), 2u);
  EXPECT_EQ(r->steps[0].junction, core::JunctionType::kL);
  EXPECT_FLOAT_EQ(r->steps[0].turn_rad, std::numbers::pi_v<float> / 2);
  EXPECT_FLOAT_EQ(r->steps[0].travelled_m, 12.5f);
  ASSERT_EQ(r->steps[0].objects.size(), 2u);
  EXPECT_EQ(r->steps[0].objects[0].class_id, 13);  // COCO "bench"
  EXPECT_FLOAT_EQ(r->steps[0].objects[0].d_n_m, 3.0f);
  EXPECT_FLOAT_EQ(r->steps[0].objects[0].d_e_m, -1.5f);
  EXPECT_EQ(r->steps[0].objects[1].class_id, 58);
  EXPECT_FLOAT_EQ(r->steps[0].objects[1].d_e_m, 0.f);
  // The last step ends inside an edge: no junction reached.
  EXPECT_EQ(r->steps[1].junction, core::JunctionType::kNone);
  EXPECT_FLOAT_EQ(r->steps[1].turn_rad, 0.f);
}

TEST(ParseObservation, TheFirstNodeIsMissedUnlessSaid) {
  Result<core::LocalizeRequest> r = ParseObservation(R"({"steps": [{"junction": "END", "travelled_m": 3}]})");
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_FALSE(r->first_node_detected);
  EXPECT_EQ(r->first_junction, core::JunctionType::kNone);
}

TEST(ParseObservation, FormErrorsNameTheField) {
  EXPECT_EQ(ParseObservation("{").status().message(), "observation: not valid JSON");
  EXPECT_EQ(ParseObservation(R"({"stepz": []})").status().message(), "stepz: unknown key");
  EXPECT_EQ(ParseObservation(R"({})").status().message(), "steps: expected an array");
  EXPECT_EQ(ParseObservation(R"({"steps": [{"junction": "Y", "travelled_m": 1}]})").status().message(),
            "steps[0].junction: 'Y' is not END, T, L, CROSS or NONE");
  EXPECT_EQ(ParseObservation(R"({"steps": [{"junction": "T"}]})").status().message(), "steps[0].travelled_m: missing");
  EXPECT_EQ(ParseObservation(R"({"steps": [{"travelled_m": "far"}]})").status().message(),
            "steps[0].travelled_m: expected a number");
  EXPECT_EQ(ParseObservation(R"({"steps": [{"travelled_m": 1, "objects": [{"class": "door", "d_n_m": 1}]}]})")
                .status()
                .message(),
            "steps[0].objects[0].class: 'door' is not a COCO class name");
  EXPECT_EQ(ParseObservation(R"({"steps": [{"travelled_m": 1, "objects": [{"class": 80, "d_n_m": 1}]}]})")
                .status()
                .message(),
            "steps[0].objects[0].class: expected a COCO class name or an id below 80");
  EXPECT_EQ(ParseObservation(R"({"first_node_detected": true, "steps": []})").status().message(),
            "first_junction: needed when first_node_detected is true (END, T, L or CROSS)");
}

TEST(ParseObservation, ValuesAreLeftToTheDaemon) {
  // An empty path or a negative length is the service's error (the same for every client).
  Result<core::LocalizeRequest> r = ParseObservation(R"({"steps": [{"travelled_m": -4}]})");
  ASSERT_TRUE(r.ok());
  EXPECT_FLOAT_EQ(r->steps[0].travelled_m, -4.f);
  EXPECT_TRUE(ParseObservation(R"({"steps": []})").ok());
}

// placegraph-fuzz-observation-file: 1e300 became an infinite float, which FormatObservation then
// wrote as null (tests/fuzz/regressions/observation-file/).
TEST(ParseObservation, ANumberBeyondAFloatIsRefusedNamingTheField) {
  Result<core::LocalizeRequest> r =
      ParseObservation(R"({"robot_id": "r", "steps": [{"travelled_m": 1e300}]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), "steps[0].travelled_m: beyond a float's range");
  r = ParseObservation(R"({"robot_id": "r", "steps": [{"travelled_m": 1, "objects": [{"class": 1, "d_n_m": -4e38}]}]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), "steps[0].objects[0].d_n_m: beyond a float's range");
}

TEST(ParseObservation, NanIsNotJson) {
  EXPECT_FALSE(ParseObservation(R"({"robot_id": "r", "steps": [{"travelled_m": nan}]})").ok());
}

// placegraph-fuzz-observation-file (tests/fuzz/regressions/observation-file/robot_id_not_utf8.json).
TEST(FormatObservation, ARobotIdThatIsNotUtf8ParsesBackAsItWas) {
  core::LocalizeRequest request;
  request.robot_id = "ro\xf2" "bot-1";
  Result<core::LocalizeRequest> back = ParseObservation(FormatObservation(request));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_EQ(back->robot_id, request.robot_id);
}

TEST(FormatObservation, ParsesBackAsItWas) {
  core::LocalizeRequest r;
  r.robot_id = "r2";
  r.first_node_detected = true;
  r.first_junction = core::JunctionType::kCross;
  r.steps.push_back({core::JunctionType::kEnd, -0.5f, 14.25f, {{13, 1.5f, 6.f, 0}}});
  r.steps.push_back({core::JunctionType::kNone, 0.f, 2.5f, {}});
  Result<core::LocalizeRequest> back = ParseObservation(FormatObservation(r));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_EQ(back->robot_id, "r2");
  EXPECT_TRUE(back->first_node_detected);
  EXPECT_EQ(back->first_junction, core::JunctionType::kCross);
  ASSERT_EQ(back->steps.size(), 2u);
  EXPECT_EQ(back->steps[0].junction, core::JunctionType::kEnd);
  EXPECT_FLOAT_EQ(back->steps[0].turn_rad, -0.5f);
  EXPECT_FLOAT_EQ(back->steps[0].travelled_m, 14.25f);
  ASSERT_EQ(back->steps[0].objects.size(), 1u);
  EXPECT_EQ(back->steps[0].objects[0].class_id, 13);
  EXPECT_FLOAT_EQ(back->steps[0].objects[0].d_e_m, 1.5f);
  EXPECT_FLOAT_EQ(back->steps[0].objects[0].d_n_m, 6.f);
  EXPECT_EQ(back->steps[1].junction, core::JunctionType::kNone);
}

TEST(ReadObservationFile, TheShippedExampleReads) {
  const char* source = std::getenv("PLACEGRAPH_SOURCE_DIR");
  ASSERT_NE(source, nullptr);
  Result<core::LocalizeRequest> r = ReadObservationFile(std::string(source) + "/data/examples/observation.json");
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->first_junction, core::JunctionType::kT);
  ASSERT_EQ(r->steps.size(), 3u);
  EXPECT_EQ(r->steps[2].junction, core::JunctionType::kNone);  // still inside the corridor
}

TEST(ReadObservationFile, AMissingFileIsNamed) {
  EXPECT_EQ(ReadObservationFile("/nonexistent/obs.json").status().message(),
            "--observation '/nonexistent/obs.json': cannot be read");
}

}  // namespace
}  // namespace placegraph::cli
