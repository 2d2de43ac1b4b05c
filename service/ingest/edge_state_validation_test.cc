#include "service/ingest/edge_state_validation.h"

#include <gtest/gtest.h>

namespace placegraph::ingest {
namespace {

core::EdgeStateReport Report(std::string reason) { return {"lab", "robot-a", 12, true, std::move(reason), 5}; }

TEST(ValidateEdgeStateReport, PrintableReasonsUpToTheBoundPass) {
  EXPECT_FALSE(ValidateEdgeStateReport(Report(""), {}));
  EXPECT_FALSE(ValidateEdgeStateReport(Report("pallet in the corridor, Flur 2 (Tür zu)"), {}));
  EXPECT_FALSE(ValidateEdgeStateReport(Report(std::string(256, 'x')), {}));
}

TEST(ValidateEdgeStateReport, ABadReasonIsABadValue) {
  for (const std::string& reason : {std::string(257, 'x'), std::string("door\nclosed"), std::string("\xff\xfe"),
                                    std::string("a\xe2\x80\xaeb")}) {
    const std::optional<Rejection> r = ValidateEdgeStateReport(Report(reason), {});
    ASSERT_TRUE(r) << reason;
    EXPECT_EQ(r->reason, core::RejectReason::kBadValue) << reason;
  }
}

TEST(ValidateEdgeStateReport, IdsFollowTheRulesOfEveryRobotSample) {
  core::EdgeStateReport bad = Report("");
  bad.robot_id = "";
  ASSERT_TRUE(ValidateEdgeStateReport(bad, {}));
  EXPECT_EQ(ValidateEdgeStateReport(bad, {})->reason, core::RejectReason::kBadRobotId);
  bad = Report("");
  bad.map_id = std::string(65, 'm');
  ASSERT_TRUE(ValidateEdgeStateReport(bad, {}));
  EXPECT_EQ(ValidateEdgeStateReport(bad, {})->reason, core::RejectReason::kBadMapId);
}

}  // namespace
}  // namespace placegraph::ingest
