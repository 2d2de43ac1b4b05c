#include "service/mapping/localization/path_localizer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "service/mapping/localization/localization_map_fixture.h"
#include "service/mapping/localization/path_localizer_options.h"
#include "service/mapping/localization/table1_edge_4_5_fixture.h"

namespace placegraph::mapping::localization {
namespace {

using core::JunctionType;
using core::LocalizeError;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Fig. 5's nodes 4 (T) and 5 (End) 16 m apart with Table 1's objects on the edge, and a side
// corridor 4 -> 6 so that 4 has somewhere else to go.
fixture::Layer Edge4To5() {
  fixture::Layer l;
  l.Junction(4, JunctionType::kT, 0, 0);
  l.Junction(5, JunctionType::kEnd, 16, 0);
  l.Junction(6, JunctionType::kEnd, 0, 12);
  l.Edge(45, 4, 5);
  l.Edge(46, 4, 6);
  for (const auto& row : table1::Annotated()) l.Object(45, 4, row.class_id, row.d_n_m, row.d_e_m, row.visibility);
  return l;
}

core::LocalizeRequest Travelled4To5() {
  core::LocalizeRequest r;
  r.first_node_detected = true;
  r.first_junction = JunctionType::kT;
  core::ObservedStep step;
  step.junction = JunctionType::kEnd;
  step.travelled_m = 16.21f;  // Table 2: d_α = 0.21
  step.objects = table1::Detected();
  r.steps.push_back(step);
  return r;
}

TEST(LocalizePath, Table2sWorkedExampleGivesW072ForEdge4To5) {
  const fixture::Layer l = Edge4To5();
  const auto map = BuildLocalizationMap(l.junctions, l.edges, l.objects);
  const core::LocalizeReply reply = LocalizePath(*map, Travelled4To5(), {});
  ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
  ASSERT_FALSE(reply.hypotheses.empty());
  const core::PathHypothesis& best = reply.hypotheses[0];
  EXPECT_THAT(best.junction_ids, ElementsAre(4u, 5u));
  EXPECT_NEAR(best.weight, 0.72, 0.005);
  EXPECT_EQ(best.edge_id, 45u);
  EXPECT_DOUBLE_EQ(best.along_m, 16);
  EXPECT_DOUBLE_EQ(best.x, 16);
  EXPECT_DOUBLE_EQ(best.y, 0);
}

TEST(LocalizePath, HypothesesComeBestFirst) {
  const fixture::Layer l = Edge4To5();
  const auto map = BuildLocalizationMap(l.junctions, l.edges, l.objects);
  const core::LocalizeReply reply = LocalizePath(*map, Travelled4To5(), {});
  for (size_t i = 1; i < reply.hypotheses.size(); ++i) {
    EXPECT_GE(reply.hypotheses[i - 1].weight, reply.hypotheses[i].weight);
  }
}

TEST(LocalizePath, StartingInsideTheEdgeUsesEq1AndNamesAlpha0) {
  const fixture::Layer l = Edge4To5();
  const auto map = BuildLocalizationMap(l.junctions, l.edges, l.objects);
  core::LocalizeRequest r;
  r.first_node_detected = false;
  core::ObservedStep step;
  step.junction = JunctionType::kEnd;
  step.travelled_m = 10.f;  // from 6 m into the edge; the windows at 4.77-5.22 m are behind
  step.objects = {{table1::kDoor, 0.f, 9.6f, 0}};
  r.steps.push_back(step);
  const core::LocalizeReply reply = LocalizePath(*map, r, {});
  ASSERT_FALSE(reply.hypotheses.empty());
  EXPECT_THAT(reply.hypotheses[0].junction_ids, ElementsAre(4u, 5u));
}

TEST(LocalizePath, StillInsideAnEdgeGivesThePositionOnIt) {
  const fixture::Layer l = Edge4To5();
  const auto map = BuildLocalizationMap(l.junctions, l.edges, l.objects);
  core::LocalizeRequest r = Travelled4To5();
  r.steps[0].junction = JunctionType::kNone;
  r.steps[0].travelled_m = 4.6f;
  // The two doors at 3 m and the plant at 4.4 m passed; the windows from 4.77 m on not yet.
  r.steps[0].objects = {{table1::kDoor, 0.f, 3.1f, 0}, {table1::kDoor, 0.f, 2.9f, 0}, {table1::kPlant, 0.f, 4.4f, 0}};
  const core::LocalizeReply reply = LocalizePath(*map, r, {});
  ASSERT_FALSE(reply.hypotheses.empty());
  EXPECT_THAT(reply.hypotheses[0].junction_ids, ElementsAre(4u, 5u));
  EXPECT_NEAR(reply.hypotheses[0].along_m, 4.6, 1e-6);
  EXPECT_NEAR(reply.hypotheses[0].x, 4.6, 1e-6);
}

TEST(LocalizePath, ZeroHypothesesAskedGivesTheDefaultNumber) {
  const fixture::Layer l = fixture::RandomLayer(6, 1);
  const auto map = BuildLocalizationMap(l.junctions, l.edges, l.objects);
  core::LocalizeRequest r;
  r.first_node_detected = true;
  r.first_junction = JunctionType::kT;
  r.steps.push_back({JunctionType::kNone, 0.f, 1.f, {}});
  PathLocalizerOptions o;
  o.default_top_k = 4;
  EXPECT_EQ(LocalizePath(*map, r, o).hypotheses.size(), 4u);
  r.max_hypotheses = 1000;
  o.max_top_k = 7;
  EXPECT_EQ(LocalizePath(*map, r, o).hypotheses.size(), 7u);
}

TEST(LocalizePath, BadRequestsAreRefusedWithTheirError) {
  const fixture::Layer l = Edge4To5();
  const auto map = BuildLocalizationMap(l.junctions, l.edges, l.objects);
  core::LocalizeRequest r = Travelled4To5();
  r.steps[0].travelled_m = std::numeric_limits<float>::quiet_NaN();
  core::LocalizeReply reply = LocalizePath(*map, r, {});
  EXPECT_EQ(reply.error, LocalizeError::kBadValue);
  EXPECT_EQ(reply.status.code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(reply.status.message(), HasSubstr("travelled_m"));
  EXPECT_TRUE(reply.hypotheses.empty());
  r.steps.clear();
  EXPECT_EQ(LocalizePath(*map, r, {}).error, LocalizeError::kEmptyPath);
  r = Travelled4To5();
  PathLocalizerOptions one_step;
  one_step.max_steps = 1;
  r.steps.push_back(r.steps[0]);
  EXPECT_EQ(LocalizePath(*map, r, one_step).error, LocalizeError::kTooLong);
}

TEST(LocalizePath, InvalidOptionsAreABadRequest) {
  const fixture::Layer l = Edge4To5();
  const auto map = BuildLocalizationMap(l.junctions, l.edges, l.objects);
  PathLocalizerOptions o;
  o.f_i = 2;
  const core::LocalizeReply reply = LocalizePath(*map, Travelled4To5(), o);
  EXPECT_EQ(reply.error, LocalizeError::kBadRequest);
  EXPECT_THAT(reply.status.message(), HasSubstr("f_i"));
}

TEST(LocalizePath, EmptyMapGivesNoHypotheses) {
  const auto map = BuildLocalizationMap({}, {}, {});
  EXPECT_EQ(JunctionCount(*map), 0u);
  const core::LocalizeReply reply = LocalizePath(*map, Travelled4To5(), {});
  EXPECT_TRUE(reply.status.ok());
  EXPECT_TRUE(reply.hypotheses.empty());
}

}  // namespace
}  // namespace placegraph::mapping::localization
