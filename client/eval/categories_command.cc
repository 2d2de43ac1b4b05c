// `placegraph-eval categories [--floorplan F.png | --floorplans DIR] [--accuracy A] [--stay P]
// [--via-daemon]`: place categories by recursive Bayesian filtering against per-frame maximum
// likelihood (semantic-fork-topology Fig. 8).
// A simulated fleet tours the plan (default: the generated building of --seed); each keyframe in a
// room gets a simulated classifier's probability vector around the room's true category, right
// (its largest entry true) --accuracy of the frames (sim::DrawCategoryVector). Maximum likelihood
// labels each frame by its own largest entry; the filter (mapping::PlaceCategoryFilter, one per
// room, frames in the fleet's order) labels it by its place's posterior after that frame. With
// --via-daemon the robots publish their vectors with their keyframes into a real placegraphd, all
// at once, and a frame is labelled right when the daemon's final label of the place holding it is
// its room's category (the daemon's segmentation errors count against it). --floorplans runs every
// plan of the folder and gives the means of the tuning and of the validation plans (plan_split.h).
//
// The last line is one JSON object:
//   {"seed": 1, "accuracy": 0.6, "stay": 0.9, "via_daemon": false, "plan": "generated-1", "frames": 1800,
//    "places": 40, "ml_accuracy": 0.60, "filtered_accuracy": 0.93, "gain_points": 33.0,
//    "final_place_accuracy": 0.97}
// (places: rooms offline, the daemon's places labelled from vectors with --via-daemon); with
// --floorplans {"seed", "accuracy", "via_daemon", "plans": [...], "tuning": {means}, "validation": {means}}.
#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <string>

#include "client/cli/json_writer.h"
#include "client/eval/categories_via_daemon.h"
#include "client/eval/eval_commands.h"
#include "client/eval/eval_run.h"
#include "client/eval/run_flags.h"
#include "client/sim/category_vectors.h"
#include "client/sim/rng.h"
#include "service/mapping/place_category_filter.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] =
    "usage: placegraph-eval categories [--floorplan F.png | --floorplans DIR] [--seed S] [--accuracy A] [--stay P]\n"
    "                                  [--via-daemon [--robots N] [--domain D]] [--json]\n";

struct CategoryFigures {
  std::string plan;
  size_t frames = 0;
  size_t rooms = 0;
  size_t ml_right = 0;
  size_t filtered_right = 0;
  size_t places_right = 0;
};

Result<double> ReadFraction(const options::Flags& flags, const char* name) {
  const std::string& text = flags.GetString(name);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v >= 0.0 && v <= 1.0)) {
    return InvalidArgument(std::string("--") + name + " must be a number in [0, 1], got '" + text + "'");
  }
  return v;
}

Result<sim::World> LoadWorld(const options::Flags& flags, uint64_t seed) {
  if (flags.GetString("floorplan").empty()) {
    sim::BuildingOptions building;
    building.seed = seed;
    sim::LandmarkOptions landmarks;
    landmarks.seed = seed;
    return sim::MakeGeneratedWorld(building, landmarks);
  }
  PlanFiles files;
  files.floorplan = flags.GetString("floorplan");
  files.ground_truth = sim::GroundTruthPathFor(files.floorplan);
  return LoadPlanWorld(files, seed);
}

Result<CategoryFigures> Evaluate(const sim::World& world, uint64_t seed, const sim::CategoryVectorOptions& classifier,
                                 const mapping::CategoryFilterOptions& filter_options) {
  RunOptions run_options;
  run_options.seed = seed;
  auto run = SimulateEvalRun(world, run_options);
  if (!run.ok()) return run.status();
  const std::vector<std::string> categories = mapping::DefaultPlaceCategories();
  if (Status s = classifier.Validate(categories.size()); !s.ok()) return s;
  if (Status s = filter_options.Validate(categories.size()); !s.ok()) return s;
  sim::Rng rng = sim::Rng(seed).Fork(0xca7e);
  std::map<uint32_t, mapping::PlaceCategoryFilter> filters;
  std::map<uint32_t, size_t> truth_of_room;
  CategoryFigures figures;
  figures.plan = run->world_name;
  for (const core::KeyframeRef& keyframe : run->keyframe_order) {
    const auto room = run->true_rooms.find(keyframe);
    if (room == run->true_rooms.end() || room->second == 0) continue;
    const auto name = run->room_categories.find(room->second);
    if (name == run->room_categories.end()) continue;
    const auto it = std::find(categories.begin(), categories.end(), name->second);
    if (it == categories.end()) continue;
    const size_t truth = static_cast<size_t>(it - categories.begin());
    const std::vector<double> frame = sim::DrawCategoryVector(truth, categories.size(), classifier, rng);
    const size_t ml = static_cast<size_t>(std::max_element(frame.begin(), frame.end()) - frame.begin());
    auto filter = filters.try_emplace(room->second, categories.size(), filter_options).first;
    filter->second.Update(frame);
    truth_of_room[room->second] = truth;
    ++figures.frames;
    figures.ml_right += ml == truth ? 1 : 0;
    figures.filtered_right += filter->second.MapCategory() == truth ? 1 : 0;
  }
  figures.rooms = filters.size();
  for (const auto& [room, filter] : filters) figures.places_right += filter.MapCategory() == truth_of_room[room] ? 1 : 0;
  return figures;
}

double Share(size_t part, size_t whole) { return whole == 0 ? 0.0 : static_cast<double>(part) / whole; }

struct PlanFigures {
  std::string plan;
  PlanSet set = PlanSet::kValidation;
  size_t frames = 0, ml_right = 0, filtered_right = 0;
  size_t places = 0, places_right = 0;  // rooms (offline) or the daemon's labelled places
};

Result<PlanFigures> EvaluatePlan(const options::Flags& flags, const sim::World& world, uint64_t seed,
                                 const sim::CategoryVectorOptions& classifier,
                                 const mapping::CategoryFilterOptions& filter) {
  PlanFigures out;
  if (flags.GetBool("via-daemon")) {
    DaemonRunOptions daemon;
    daemon.placegraphd = DefaultPlacegraphdPath();
    daemon.domain = static_cast<int>(flags.GetInt("domain"));
    auto figures = EvaluateCategoriesViaDaemon(world, seed, static_cast<int>(flags.GetInt("robots")), classifier, daemon);
    if (!figures.ok()) return figures.status();
    out = {figures->plan, PlanSet::kValidation, figures->frames, figures->ml_right, figures->labelled_right,
           figures->places, figures->places_right};
  } else {
    auto figures = Evaluate(world, seed, classifier, filter);
    if (!figures.ok()) return figures.status();
    out = {figures->plan, PlanSet::kValidation, figures->frames, figures->ml_right, figures->filtered_right,
           figures->rooms, figures->places_right};
  }
  return out;
}

void WriteFigures(const PlanFigures& f, cli::JsonWriter& json) {
  const double ml = Share(f.ml_right, f.frames), filtered = Share(f.filtered_right, f.frames);
  json.Field("plan", f.plan)
      .Field("frames", static_cast<uint64_t>(f.frames))
      .Field("places", static_cast<uint64_t>(f.places))
      .Field("ml_accuracy", ml)
      .Field("filtered_accuracy", filtered)
      .Field("gain_points", 100.0 * (filtered - ml))
      .Field("final_place_accuracy", Share(f.places_right, f.places));
}

void PrintFigures(const PlanFigures& f, bool via_daemon, std::ostream& out) {
  const double ml = Share(f.ml_right, f.frames), filtered = Share(f.filtered_right, f.frames);
  out << f.plan << ": " << f.frames << " keyframes in " << f.places << (via_daemon ? " labelled places" : " rooms")
      << std::fixed << std::setprecision(3) << "; maximum likelihood per frame " << ml << ", "
      << (via_daemon ? "placegraphd's place labels " : "Bayesian filter ") << filtered << " ("
      << std::setprecision(1) << 100.0 * (filtered - ml) << " points better), places right "
      << std::setprecision(3) << Share(f.places_right, f.places) << std::defaultfloat << "\n";
}

// The means per plan of one set, as one JSON object under the set's name.
void WriteSet(const std::vector<PlanFigures>& plans, PlanSet set, cli::JsonWriter& json, std::ostream* out) {
  double ml = 0, filtered = 0, places = 0;
  size_t n = 0;
  for (const PlanFigures& f : plans) {
    if (f.set != set) continue;
    ++n;
    ml += Share(f.ml_right, f.frames);
    filtered += Share(f.filtered_right, f.frames);
    places += Share(f.places_right, f.places);
  }
  const double k = n == 0 ? 1.0 : static_cast<double>(n);
  json.Key(std::string(PlanSetName(set))).BeginObject();
  json.Field("plans", static_cast<uint64_t>(n))
      .Field("ml_accuracy", ml / k)
      .Field("filtered_accuracy", filtered / k)
      .Field("gain_points", 100.0 * (filtered - ml) / k)
      .Field("final_place_accuracy", places / k);
  json.EndObject();
  if (out) {
    *out << PlanSetName(set) << " (" << n << " plans): " << std::fixed << std::setprecision(3) << "maximum likelihood "
         << ml / k << ", filtered " << filtered / k << " (" << std::setprecision(1) << 100.0 * (filtered - ml) / k
         << " points better)" << std::defaultfloat << "\n";
  }
}

}  // namespace

int RunCategoriesCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  options::Flags flags;
  flags.DefineString("floorplan", "", "F.png", "a floor plan (default: the generated building of --seed)");
  DefineFolderFlags(flags);
  flags.DefineInt("seed", 1, 0, INT64_MAX, "S", "building, tours and classifier noise");
  flags.DefineString("accuracy", "0.6", "A", "share of frames the simulated classifier gets right");
  flags.DefineString("stay", "0.9", "P", "the filter's Markov stay probability (offline; placegraphd uses 0.9)");
  flags.DefineBool("via-daemon", "publish the robots' vectors into a real placegraphd and score its place labels");
  flags.DefineInt("robots", 3, 1, 64, "N", "robots publishing at once (--via-daemon)");
  flags.DefineInt("domain", 77, 0, 232, "D", "the private placegraphd's DDS domain (--via-daemon)");
  DefineOutputFlags(flags);
  sim::CategoryVectorOptions classifier;
  mapping::CategoryFilterOptions filter;
  const auto read = [&]() -> Status {
    auto accuracy = ReadFraction(flags, "accuracy");
    if (!accuracy.ok()) return accuracy.status();
    auto stay = ReadFraction(flags, "stay");
    if (!stay.ok()) return stay.status();
    classifier.accuracy = *accuracy;
    filter.stay_probability = *stay;
    return filter.Validate(mapping::DefaultPlaceCategories().size());
  };
  if (auto exit_code = ParseCommandLine(flags, args, "categories", kUsage, read, out, err)) return *exit_code;
  const uint64_t seed = static_cast<uint64_t>(flags.GetInt("seed"));
  const bool json_only = flags.GetBool("json");
  const bool via_daemon = flags.GetBool("via-daemon");
  cli::JsonWriter json;
  if (flags.GetString("floorplans").empty()) {
    auto world = LoadWorld(flags, seed);
    if (!world.ok()) {
      err << "placegraph-eval categories: " << world.status().ToString() << "\n";
      return kExitFailed;
    }
    auto figures = EvaluatePlan(flags, *world, seed, classifier, filter);
    if (!figures.ok()) {
      err << "placegraph-eval categories: " << figures.status().ToString() << "\n";
      return kExitFailed;
    }
    if (!json_only) PrintFigures(*figures, via_daemon, out);
    json.BeginObject().Field("seed", seed).Field("accuracy", classifier.accuracy).Field("stay", filter.stay_probability);
    json.Field("via_daemon", via_daemon);
    WriteFigures(*figures, json);
    json.EndObject();
    out << json.str() << "\n";
    return kExitOk;
  }
  auto folder = OpenPlanFolder(flags, 0.05, "categories", out, err);
  if (const int* exit_code = std::get_if<int>(&folder)) return *exit_code;
  const PlanFolder& plans = std::get<PlanFolder>(folder);
  std::vector<PlanFigures> all;
  for (const PlanFiles& files : plans.plans) {
    auto world = LoadPlanWorld(files, seed);
    auto figures = world.ok() ? EvaluatePlan(flags, *world, seed, classifier, filter) : Result<PlanFigures>(world.status());
    if (!figures.ok()) {
      err << "placegraph-eval categories: " << files.floorplan.string() << ": " << figures.status().ToString() << "\n";
      return kExitFailed;
    }
    figures->plan = files.floorplan.stem().string();
    figures->set = plans.split.SetOf(figures->plan);
    if (!json_only) PrintFigures(*figures, via_daemon, out);
    all.push_back(std::move(figures).value());
  }
  json.BeginObject().Field("seed", seed).Field("accuracy", classifier.accuracy).Field("via_daemon", via_daemon);
  json.Key("plans").BeginArray();
  for (const PlanFigures& f : all) {
    json.BeginObject();
    WriteFigures(f, json);
    json.EndObject();
  }
  json.EndArray();
  WriteSet(all, PlanSet::kTuning, json, json_only ? nullptr : &out);
  WriteSet(all, PlanSet::kValidation, json, json_only ? nullptr : &out);
  json.EndObject();
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace placegraph::eval
