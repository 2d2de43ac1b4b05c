// `placegraph-eval fleet`: does a larger fleet sharing one map make more redundant places? Every
// plan of a folder is mapped by N robots and by M (default 1) on the same seeds; per plan the
// table gives each fleet's RR and redundant nodes per room (FP / RTN), the mean of their
// seed-by-seed differences and its standard error, and each fleet's recall (RR rises with
// recall too: each room found is a node).
//
// The last line is one JSON object:
//   {"floorplans": ..., "robots": 3, "against": 1, "repeat": 5, "seed": 1, "ablate": "none", "profile": "ideal",
//    "plans": [{"plan": "lab_ipa", "rr": ..., "rr_against": ..., "rr_diff": ..., "rr_diff_se": ...,
//               "fp_per_room": ..., "fp_per_room_against": ..., "fp_per_room_diff": ...,
//               "fp_per_room_diff_se": ..., "recall": ..., "recall_against": ...}, ...],
//    "failed": [{"plan": ..., "error": ...}],
//    "tuning": {"plans": [...], "rr": ..., "rr_against": ..., "fp_per_room": ..., "fp_per_room_against": ...,
//               "recall": ..., "recall_against": ...},   // means over the tuning plans (--split)
//    "validation": {...},                                // ... and over every other plan
//    "rr_higher": ["lab_ipa", ...],              // plans where N robots' mean RR is higher
//    "rr_higher_beyond_2se": [...],              // ... by more than twice its standard error
//    "fp_per_room_higher": [...], "fp_per_room_higher_beyond_2se": [...]}
// Without the default folder it prints why and {"skipped": "..."}, exit 0, as `all` does.
#include <string>
#include <variant>
#include <vector>

#include "client/cli/cell_format.h"
#include "client/cli/json_writer.h"
#include "client/cli/table_printer.h"
#include "client/eval/eval_commands.h"
#include "client/eval/paired_difference.h"
#include "client/eval/place_evaluation.h"
#include "client/eval/run_flags.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] = "usage: placegraph-eval fleet [--floorplans DIR] [--robots N] [--against M] [flags]\n";

// One plan's two fleets over the same seeds (in each PairedDifference, a is the fleet compared).
struct FleetComparison {
  std::string plan;
  PairedDifference rr, fp_per_room;
  double recall = 0.0, recall_against = 0.0;
};

double FpPerRoom(const PlaceScore& s) { return s.rtn == 0 ? 0.0 : static_cast<double>(s.fp) / s.rtn; }

FleetComparison Compare(const PlaceEvaluation& fleet, const PlaceEvaluation& against) {
  const auto per_run = [](const PlaceEvaluation& e, double (*metric)(const PlaceScore&)) {
    std::vector<double> values;
    for (const SeedScore& run : e.runs) values.push_back(metric(run.score));
    return values;
  };
  const auto rr = [](const PlaceScore& s) { return s.rr; };
  FleetComparison c;
  c.plan = fleet.plan;
  c.rr = Pair(per_run(fleet, rr), per_run(against, rr));
  c.fp_per_room = Pair(per_run(fleet, FpPerRoom), per_run(against, FpPerRoom));
  c.recall = fleet.summary.recall.mean;
  c.recall_against = against.summary.recall.mean;
  return c;
}

bool Higher(const PairedDifference& d) { return d.mean > 0.0; }
bool BeyondTwoStandardErrors(const PairedDifference& d) { return d.mean > 2.0 * d.standard_error && d.mean > 0.0; }

void WritePlanList(const std::vector<FleetComparison>& plans, const char* key,
                   bool (*keep)(const FleetComparison&), cli::JsonWriter& json) {
  json.Key(key).BeginArray();
  for (const FleetComparison& c : plans) {
    if (keep(c)) json.String(c.plan);
  }
  json.EndArray();
}

void PrintTable(const std::vector<FleetComparison>& plans, int robots, int against, std::ostream& out) {
  using Align = cli::TablePrinter::Align;
  const std::string n = "(" + std::to_string(robots) + ")", m = "(" + std::to_string(against) + ")";
  cli::TablePrinter table({{"PLAN"},
                           {"RR" + n, Align::kRight},
                           {"RR" + m, Align::kRight},
                           {"DIFF", Align::kRight},
                           {"SE", Align::kRight},
                           {"FP/RTN" + n, Align::kRight},
                           {"FP/RTN" + m, Align::kRight},
                           {"DIFF", Align::kRight},
                           {"SE", Align::kRight},
                           {"RECALL" + n, Align::kRight},
                           {"RECALL" + m, Align::kRight}});
  for (const FleetComparison& c : plans) {
    table.AddRow({c.plan, cli::FormatFixed(c.rr.mean_a, 3), cli::FormatFixed(c.rr.mean_b, 3),
                  cli::FormatFixed(c.rr.mean, 3), cli::FormatFixed(c.rr.standard_error, 3),
                  cli::FormatFixed(c.fp_per_room.mean_a, 3), cli::FormatFixed(c.fp_per_room.mean_b, 3),
                  cli::FormatFixed(c.fp_per_room.mean, 3), cli::FormatFixed(c.fp_per_room.standard_error, 3),
                  cli::FormatFixed(c.recall, 3), cli::FormatFixed(c.recall_against, 3)});
  }
  table.Print(out);
  int rr_higher = 0, rr_beyond = 0, fp_higher = 0, fp_beyond = 0;
  for (const FleetComparison& c : plans) {
    rr_higher += Higher(c.rr);
    rr_beyond += BeyondTwoStandardErrors(c.rr);
    fp_higher += Higher(c.fp_per_room);
    fp_beyond += BeyondTwoStandardErrors(c.fp_per_room);
  }
  out << robots << " robots against " << against << ": RR higher on " << rr_higher << " of " << plans.size()
      << " plans (by more than 2 SE on " << rr_beyond << "), FP/RTN higher on " << fp_higher << " (by more than 2 SE on "
      << fp_beyond << ")\n";
}

// The means over one set's plans of each figure both fleets have.
struct SetMeans {
  std::vector<std::string> plans;
  double rr = 0, rr_against = 0, fp_per_room = 0, fp_per_room_against = 0, recall = 0, recall_against = 0;
};

SetMeans MeansOf(const std::vector<FleetComparison>& compared, const PlanSplit& split, PlanSet set) {
  SetMeans m;
  for (const FleetComparison& c : compared) {
    if (split.SetOf(c.plan) != set) continue;
    m.plans.push_back(c.plan);
    m.rr += c.rr.mean_a;
    m.rr_against += c.rr.mean_b;
    m.fp_per_room += c.fp_per_room.mean_a;
    m.fp_per_room_against += c.fp_per_room.mean_b;
    m.recall += c.recall;
    m.recall_against += c.recall_against;
  }
  const double n = m.plans.empty() ? 1.0 : static_cast<double>(m.plans.size());
  for (double* v : {&m.rr, &m.rr_against, &m.fp_per_room, &m.fp_per_room_against, &m.recall, &m.recall_against}) *v /= n;
  return m;
}

void WriteSetMeans(const SetMeans& m, cli::JsonWriter& json) {
  json.Key("plans").BeginArray();
  for (const std::string& plan : m.plans) json.String(plan);
  json.EndArray()
      .Field("rr", m.rr)
      .Field("rr_against", m.rr_against)
      .Field("fp_per_room", m.fp_per_room)
      .Field("fp_per_room_against", m.fp_per_room_against)
      .Field("recall", m.recall)
      .Field("recall_against", m.recall_against);
}

void PrintSetMeans(const std::vector<FleetComparison>& compared, const PlanSplit& split, std::ostream& out) {
  for (PlanSet set : {PlanSet::kTuning, PlanSet::kValidation}) {
    const SetMeans m = MeansOf(compared, split, set);
    out << "mean " << PlanSetName(set) << " (" << m.plans.size() << " plans): RR " << cli::FormatFixed(m.rr, 3)
        << " against " << cli::FormatFixed(m.rr_against, 3) << ", FP/RTN " << cli::FormatFixed(m.fp_per_room, 3)
        << " against " << cli::FormatFixed(m.fp_per_room_against, 3) << ", recall " << cli::FormatFixed(m.recall, 3)
        << " against " << cli::FormatFixed(m.recall_against, 3) << "\n";
  }
}

}  // namespace

int RunFleetCommand(const std::vector<std::string>& args, const SegmenterFactory& segmenters, std::ostream& out,
                    std::ostream& err) {
  options::Flags flags;
  DefineFolderFlags(flags);
  DefinePlanFlags(flags, /*with_files=*/false);
  DefineRunFlags(flags);
  flags.DefineInt("against", 1, 1, 64, "M", "robots in the fleet compared with (default 1)");
  DefineOutputFlags(flags);
  PlaceEvaluationOptions options;
  int against = 1;
  const auto read = [&]() -> Status {
    auto plan = ReadPlanFlags(flags, /*with_files=*/false);
    if (!plan.ok()) return plan.status();
    options.plan = *plan;
    ReadRunFlags(flags, options);
    against = static_cast<int>(flags.GetInt("against"));
    if (against == options.robots) return InvalidArgument("--against must differ from --robots");
    return Status::Ok();
  };
  if (auto exit_code = ParseCommandLine(flags, args, "fleet", kUsage, read, out, err)) return *exit_code;
  auto opened = OpenPlanFolder(flags, options.plan.resolution, "fleet", out, err);
  if (const int* exit_code = std::get_if<int>(&opened)) return *exit_code;
  const PlanFolder& folder = std::get<PlanFolder>(opened);

  std::vector<FleetComparison> compared;
  std::vector<std::pair<std::string, Status>> failed;
  for (const PlanFiles& plan : folder.plans) {
    PlaceEvaluationOptions fleet_options = options;
    fleet_options.plan = plan;
    PlaceEvaluationOptions against_options = fleet_options;
    against_options.robots = against;
    auto fleet = EvaluatePlaces(fleet_options, segmenters);
    auto baseline = fleet.ok() ? EvaluatePlaces(against_options, segmenters) : fleet;
    if (!baseline.ok()) {
      err << "placegraph-eval fleet: " << plan.floorplan.string() << ": " << baseline.status().ToString() << "\n";
      failed.emplace_back(plan.floorplan.stem().string(), baseline.status());
      continue;
    }
    compared.push_back(Compare(*fleet, *baseline));
  }
  if (!flags.GetBool("json")) {
    out << folder.dir.string() << ": " << folder.plans.size() << " plans, " << options.robots << " robots against "
        << against << ", " << options.repeat << " run(s) each from seed " << options.seed << ", ablate "
        << AblationName(options.ablation) << "\n";
    PrintTable(compared, options.robots, against, out);
    PrintSetMeans(compared, folder.split, out);
  }
  cli::JsonWriter json;
  json.BeginObject()
      .Field("floorplans", folder.dir.string())
      .Field("robots", options.robots)
      .Field("against", against)
      .Field("repeat", options.repeat)
      .Field("seed", options.seed)
      .Field("ablate", std::string(AblationName(options.ablation)))
      .Field("profile", std::string(sim::SensorProfileName(options.profile)));
  json.Key("plans").BeginArray();
  for (const FleetComparison& c : compared) {
    json.BeginObject()
        .Field("plan", c.plan)
        .Field("rr", c.rr.mean_a)
        .Field("rr_against", c.rr.mean_b)
        .Field("rr_diff", c.rr.mean)
        .Field("rr_diff_se", c.rr.standard_error)
        .Field("fp_per_room", c.fp_per_room.mean_a)
        .Field("fp_per_room_against", c.fp_per_room.mean_b)
        .Field("fp_per_room_diff", c.fp_per_room.mean)
        .Field("fp_per_room_diff_se", c.fp_per_room.standard_error)
        .Field("recall", c.recall)
        .Field("recall_against", c.recall_against)
        .EndObject();
  }
  json.EndArray().Key("failed").BeginArray();
  for (const auto& [plan, status] : failed) json.BeginObject().Field("plan", plan).Field("error", status.ToString()).EndObject();
  json.EndArray();
  for (PlanSet set : {PlanSet::kTuning, PlanSet::kValidation}) {
    json.Key(std::string(PlanSetName(set))).BeginObject();
    WriteSetMeans(MeansOf(compared, folder.split, set), json);
    json.EndObject();
  }
  WritePlanList(compared, "rr_higher", [](const FleetComparison& c) { return Higher(c.rr); }, json);
  WritePlanList(compared, "rr_higher_beyond_2se", [](const FleetComparison& c) { return BeyondTwoStandardErrors(c.rr); }, json);
  WritePlanList(compared, "fp_per_room_higher", [](const FleetComparison& c) { return Higher(c.fp_per_room); }, json);
  WritePlanList(compared, "fp_per_room_higher_beyond_2se",
                [](const FleetComparison& c) { return BeyondTwoStandardErrors(c.fp_per_room); }, json);
  out << json.EndObject().str() << "\n";
  return failed.empty() ? kExitOk : kExitFailed;
}

}  // namespace placegraph::eval
