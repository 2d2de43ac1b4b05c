// `placegraph-eval scans --csv FILE --angle-min-deg A --angle-increment-deg D --range-max R`:
// classifies real scans with the shipped junction model, one scan a row (ranges in metres,
// comma-separated; NaN, inf and values below --range-min read as the signature says).
//
// The last line is one JSON object:
//   {"scans": 40, "refused": 0, "predictions": ["T", "NONE", ...],
//    "counts": {"NONE": 12, "END": 3, "T": 20, "L": 5, "CROSS": 0}, "label": "T", "accuracy": 0.5}
// ("label" and "accuracy" only with --label; a refused scan's prediction is "INVALID").
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include "client/cli/json_writer.h"
#include "client/eval/eval_commands.h"
#include "client/eval/junction_evaluation.h"
#include "client/eval/run_flags.h"
#include "client/train/junction_class_names.h"
#include "service/mapping/junctions/svm_junction_classifier.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] =
    "usage: placegraph-eval scans --csv FILE --angle-min-deg A --angle-increment-deg D --range-max R\n"
    "                             [--range-min R0] [--label CLASS] [--model FILE] [--json]\n";

struct ScansOptions {
  std::string csv;
  double angle_min_deg = 0.0;
  double angle_increment_deg = 0.0;
  double range_max_m = 0.0;
  double range_min_m = 0.05;
  std::optional<core::JunctionType> label;
  std::filesystem::path model = DefaultJunctionModelPath();
};

void DefineFlags(options::Flags& flags) {
  DefineOutputFlags(flags);
  flags.DefineString("csv", "", "FILE", "one scan a row, ranges in metres, comma-separated");
  flags.DefineString("angle-min-deg", "", "A", "angle of the first beam from the heading (left positive)");
  flags.DefineString("angle-increment-deg", "", "D", "angle between beams (> 0)");
  flags.DefineString("range-max", "", "R", "the scanner's range; readings at or beyond it are open space");
  flags.DefineString("range-min", "0.05", "R0", "readings below it are no reading (filled in)");
  flags.DefineString("label", "", "CLASS", "the true class of every row (NONE, END, T, L, CROSS): prints accuracy");
  flags.DefineString("model", "", "FILE", "SVM model (default: the shipped data/junction_model.yml.gz)");
}

Result<double> ParseNumber(const options::Flags& flags, const char* name) {
  const std::string& text = flags.GetString(name);
  if (text.empty()) return InvalidArgument(std::string("--") + name + " is required");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || end == text.c_str() || *end != '\0' || !std::isfinite(v)) {
    return InvalidArgument(std::string("--") + name + ": '" + text + "' is not a number");
  }
  return v;
}

Status ReadOptions(const options::Flags& flags, ScansOptions& options) {
  options.csv = flags.GetString("csv");
  if (options.csv.empty()) return InvalidArgument("--csv is required");
  for (auto [name, target] : {std::pair{"angle-min-deg", &options.angle_min_deg},
                              std::pair{"angle-increment-deg", &options.angle_increment_deg},
                              std::pair{"range-max", &options.range_max_m}, std::pair{"range-min", &options.range_min_m}}) {
    Result<double> v = ParseNumber(flags, name);
    if (!v.ok()) return v.status();
    *target = *v;
  }
  if (!(options.angle_increment_deg > 0.0)) return InvalidArgument("--angle-increment-deg must be > 0");
  if (!(options.range_max_m > 0.0)) return InvalidArgument("--range-max must be > 0");
  if (!(options.range_min_m >= 0.0)) return InvalidArgument("--range-min must be >= 0");
  if (!flags.GetString("label").empty()) {
    options.label = train::ParseJunctionClass(flags.GetString("label"));
    if (!options.label) return InvalidArgument("--label: '" + flags.GetString("label") + "' is no class (NONE, END, T, L, CROSS)");
  }
  if (!flags.GetString("model").empty()) options.model = flags.GetString("model");
  return Status::Ok();
}

// Each non-empty row that is not a '#' comment: its ranges.
Result<std::vector<std::vector<float>>> ReadRows(const std::string& path) {
  std::ifstream in(path);
  if (!in) return NotFound("cannot read " + path);
  std::vector<std::vector<float>> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<float> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      char* end = nullptr;
      const float v = std::strtof(cell.c_str(), &end);
      while (end != nullptr && (*end == ' ' || *end == '\r' || *end == '\t')) ++end;
      if (end == cell.c_str() || *end != '\0') {
        return InvalidArgument(path + ":" + std::to_string(number) + ": '" + cell + "' is not a range");
      }
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

int RunScansCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  options::Flags flags;
  DefineFlags(flags);
  ScansOptions options;
  const auto read = [&] { return ReadOptions(flags, options); };
  if (auto exit_code = ParseCommandLine(flags, args, "scans", kUsage, read, out, err)) return *exit_code;
  auto classifier = mapping::junctions::SvmJunctionClassifier::Load(options.model);
  if (!classifier.ok()) {
    err << "placegraph-eval scans: " << classifier.status().ToString() << "\n";
    return kExitFailed;
  }
  Result<std::vector<std::vector<float>>> rows = ReadRows(options.csv);
  if (!rows.ok()) {
    err << "placegraph-eval scans: " << rows.status().ToString() << "\n";
    return kExitFailed;
  }
  mapping::junctions::ScanSignatureOptions signature = (*classifier)->signature_options();
  signature.min_range_m = options.range_min_m;
  std::vector<std::string> predictions;
  std::array<int, train::kJunctionClasses> counts{};
  int refused = 0, right = 0;
  for (std::vector<float>& ranges : *rows) {
    core::Scan scan;
    scan.angle_min_rad = static_cast<float>(options.angle_min_deg * std::numbers::pi / 180.0);
    scan.angle_increment_rad = static_cast<float>(options.angle_increment_deg * std::numbers::pi / 180.0);
    scan.range_max_m = static_cast<float>(options.range_max_m);
    scan.ranges_m = std::move(ranges);
    Result<std::vector<float>> d = mapping::junctions::ScanSignature(scan, signature);
    Result<core::JunctionType> type = d.ok() ? (*classifier)->ClassifySignature(*d) : Result<core::JunctionType>(d.status());
    if (!type.ok()) {
      ++refused;
      predictions.push_back("INVALID");
      continue;
    }
    predictions.emplace_back(train::JunctionClassName(*type));
    ++counts[static_cast<size_t>(*type)];
    right += options.label && *type == *options.label ? 1 : 0;
  }
  const double accuracy = rows->empty() ? 0.0 : static_cast<double>(right) / static_cast<double>(rows->size());
  if (!flags.GetBool("json")) {
    for (size_t i = 0; i < predictions.size(); ++i) out << i + 1 << " " << predictions[i] << "\n";
    out << rows->size() << " scans, " << refused << " refused:";
    for (const core::JunctionType t : train::kAllJunctionClasses) {
      out << " " << train::JunctionClassName(t) << " " << counts[static_cast<size_t>(t)];
    }
    out << "\n";
    if (options.label) out << "accuracy against " << train::JunctionClassName(*options.label) << ": " << accuracy << "\n";
  }
  cli::JsonWriter json;
  json.BeginObject();
  json.Field("scans", static_cast<int64_t>(rows->size()));
  json.Field("refused", refused);
  json.Key("predictions").BeginArray();
  for (const std::string& p : predictions) json.String(p);
  json.EndArray();
  json.Key("counts").BeginObject();
  for (const core::JunctionType t : train::kAllJunctionClasses) {
    json.Field(train::JunctionClassName(t), counts[static_cast<size_t>(t)]);
  }
  json.EndObject();
  if (options.label) {
    json.Field("label", train::JunctionClassName(*options.label));
    json.Field("accuracy", accuracy);
  }
  json.EndObject();
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace placegraph::eval
