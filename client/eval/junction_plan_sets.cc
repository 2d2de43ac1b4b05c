#include "client/eval/junction_plan_sets.h"

#include <iomanip>
#include <optional>
#include <string>

namespace placegraph::eval {
namespace {

constexpr char kUrg[] = "urg-270";

struct SetMeans {
  int plans = 0;
  int mapped = 0;
  double accuracy = 0, without_none = 0, urg = 0;
  int urg_plans = 0;
  double precision = 0, recall = 0, type_accuracy = 0, typed_recall = 0;
  size_t built = 0, truth = 0, off_corridors = 0;  // summed over plans
  std::optional<JunctionMissCauses> misses;        // summed, when the maps were made in-process
  train::JunctionConfusion confusion;
};

void AddMisses(const JunctionMissCauses& a, JunctionMissCauses& sum) {
  sum.unmatched_near += a.unmatched_near;
  sum.not_admitted += a.not_admitted;
  sum.low_support += a.low_support;
  sum.below_n_min += a.below_n_min;
  sum.no_cluster += a.no_cluster;
  sum.read_as_none += a.read_as_none;
  sum.no_straight_scan += a.no_straight_scan;
}

SetMeans MeansOf(const std::vector<PlanJunctionOutcome>& outcomes, PlanSet set) {
  SetMeans m;
  for (const PlanJunctionOutcome& o : outcomes) {
    if (o.set != set) continue;
    ++m.plans;
    m.accuracy += o.figures.confusion.Accuracy();
    m.without_none += o.figures.confusion.AccuracyWithoutNone();
    m.confusion.Merge(o.figures.confusion);
    if (auto it = o.figures.by_scanner.find(kUrg); it != o.figures.by_scanner.end()) {
      m.urg += it->second.Accuracy();
      ++m.urg_plans;
    }
    if (o.map) {
      ++m.mapped;
      m.precision += o.map->score.precision;
      m.recall += o.map->score.recall;
      m.type_accuracy += o.map->score.type_accuracy;
      m.typed_recall += o.map->score.typed_recall;
      m.built += o.map->score.built;
      m.truth += o.map->score.truth;
      m.off_corridors += o.map->built_off_corridors;
      if (o.map->misses) AddMisses(*o.map->misses, m.misses ? *m.misses : m.misses.emplace());
    }
  }
  if (m.plans > 0) {
    m.accuracy /= m.plans;
    m.without_none /= m.plans;
  }
  if (m.urg_plans > 0) m.urg /= m.urg_plans;
  if (m.mapped > 0) {
    m.precision /= m.mapped;
    m.recall /= m.mapped;
    m.type_accuracy /= m.mapped;
    m.typed_recall /= m.mapped;
  }
  return m;
}

double UrgAccuracy(const JunctionFigures& f) {
  auto it = f.by_scanner.find(kUrg);
  return it == f.by_scanner.end() ? 0.0 : it->second.Accuracy();
}

}  // namespace

void PrintPlanSets(const std::vector<PlanJunctionOutcome>& outcomes, std::ostream& out) {
  out << std::left << std::setw(18) << "plan" << std::setw(12) << "set" << std::right << std::setw(9) << "accuracy"
      << std::setw(12) << "w/o NONE" << std::setw(9) << "urg-270" << std::setw(8) << "built" << std::setw(6) << "true"
      << std::setw(11) << "precision" << std::setw(8) << "recall" << std::setw(7) << "type" << std::setw(8) << "typed"
      << "\n"
      << std::fixed << std::setprecision(3);
  for (const PlanJunctionOutcome& o : outcomes) {
    out << std::left << std::setw(18) << o.figures.plan << std::setw(12) << PlanSetName(o.set) << std::right
        << std::setw(9) << o.figures.confusion.Accuracy() << std::setw(12) << o.figures.confusion.AccuracyWithoutNone()
        << std::setw(9) << UrgAccuracy(o.figures);
    if (o.map) {
      out << std::setw(8) << o.map->score.built << std::setw(6) << o.map->score.truth << std::setw(11)
          << o.map->score.precision << std::setw(8) << o.map->score.recall << std::setw(7)
          << o.map->score.type_accuracy << std::setw(8) << o.map->score.typed_recall;
    }
    out << "\n";
  }
  for (const PlanSet set : {PlanSet::kTuning, PlanSet::kValidation}) {
    const SetMeans m = MeansOf(outcomes, set);
    if (m.plans == 0) continue;
    out << std::left << std::setw(18) << "mean" << std::setw(12) << PlanSetName(set) << std::right << std::setw(9)
        << m.accuracy << std::setw(12) << m.without_none << std::setw(9) << m.urg;
    if (m.mapped > 0) {
      out << std::setw(14) << "" << std::setw(11) << m.precision << std::setw(8) << m.recall << std::setw(7)
          << m.type_accuracy << std::setw(8) << m.typed_recall;
    }
    out << "\n";
  }
  out << std::defaultfloat;
  for (const PlanSet set : {PlanSet::kTuning, PlanSet::kValidation}) {
    const SetMeans m = MeansOf(outcomes, set);
    if (m.plans == 0) continue;
    out << PlanSetName(set) << " plans pooled: accuracy " << std::fixed << std::setprecision(4)
        << m.confusion.Accuracy() << ", without NONE " << m.confusion.AccuracyWithoutNone() << std::defaultfloat
        << "\n";
    m.confusion.PrintTable(out);
  }
}

void WritePlanSets(const std::vector<PlanJunctionOutcome>& outcomes, cli::JsonWriter& json) {
  json.Key("plans").BeginArray();
  for (const PlanJunctionOutcome& o : outcomes) {
    json.BeginObject().Field("set", std::string(PlanSetName(o.set)));
    WriteJunctionFigures(o.figures, json);
    if (o.map) WriteJunctionMapFields(*o.map, json);
    json.EndObject();
  }
  json.EndArray();
  for (const PlanSet set : {PlanSet::kTuning, PlanSet::kValidation}) {
    const SetMeans m = MeansOf(outcomes, set);
    json.Key(std::string(PlanSetName(set))).BeginObject();
    json.Field("plans", m.plans);
    json.Field("accuracy", m.accuracy);
    json.Field("accuracy_without_none", m.without_none);
    json.Field("urg_accuracy", m.urg);
    json.Field("pooled_accuracy", m.confusion.Accuracy());
    json.Field("pooled_accuracy_without_none", m.confusion.AccuracyWithoutNone());
    if (m.mapped > 0) {
      json.Field("map_precision", m.precision);
      json.Field("map_recall", m.recall);
      json.Field("map_type_accuracy", m.type_accuracy);
      json.Field("map_typed_recall", m.typed_recall);
      json.Field("map_built", static_cast<uint64_t>(m.built));
      json.Field("map_true", static_cast<uint64_t>(m.truth));
      json.Field("map_built_off_corridors", static_cast<uint64_t>(m.off_corridors));
      if (m.misses) {
        WriteJunctionMissCauses(*m.misses, json);
      }
    }
    json.Key("confusion");
    WriteJunctionConfusion(m.confusion, json);
    json.EndObject();
  }
}

}  // namespace placegraph::eval
