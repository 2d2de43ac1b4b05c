// `placegraph-eval categories [--floorplan F.png] [--accuracy A] [--stay P]`: place categories by
// recursive Bayesian filtering against per-frame maximum likelihood (semantic-fork-topology Fig. 8).
// A simulated fleet tours the plan (default: the generated building of --seed); each keyframe in a
// room gets a simulated classifier's probability vector around the room's true category, right
// (its largest entry true) --accuracy of the frames (sim::DrawCategoryVector). Maximum likelihood
// labels each frame by its own largest entry; the filter (mapping::PlaceCategoryFilter, one per
// room, frames in the fleet's order) labels it by its place's posterior after that frame.
//
// The last line is one JSON object:
//   {"plan": "generated-1", "frames": 1800, "rooms": 40, "accuracy": 0.6, "stay": 0.9,
//    "ml_accuracy": 0.60, "filtered_accuracy": 0.93, "gain_points": 33.0, "final_place_accuracy": 0.97}
#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <string>

#include "client/cli/json_writer.h"
#include "client/eval/eval_commands.h"
#include "client/eval/eval_run.h"
#include "client/eval/run_flags.h"
#include "client/sim/category_vectors.h"
#include "client/sim/rng.h"
#include "service/mapping/place_category_filter.h"

namespace placegraph::eval {
namespace {

constexpr char kUsage[] =
    "usage: placegraph-eval categories [--floorplan F.png] [--seed S] [--accuracy A] [--stay P] [--json]\n";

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

}  // namespace

int RunCategoriesCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  options::Flags flags;
  flags.DefineString("floorplan", "", "F.png", "a floor plan (default: the generated building of --seed)");
  flags.DefineInt("seed", 1, 0, INT64_MAX, "S", "building, tours and classifier noise");
  flags.DefineString("accuracy", "0.6", "A", "share of frames the simulated classifier gets right");
  flags.DefineString("stay", "0.9", "P", "the filter's Markov stay probability");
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
  auto world = LoadWorld(flags, seed);
  if (!world.ok()) {
    err << "placegraph-eval categories: " << world.status().ToString() << "\n";
    return kExitFailed;
  }
  auto figures = Evaluate(*world, seed, classifier, filter);
  if (!figures.ok()) {
    err << "placegraph-eval categories: " << figures.status().ToString() << "\n";
    return kExitFailed;
  }
  const double ml = Share(figures->ml_right, figures->frames);
  const double filtered = Share(figures->filtered_right, figures->frames);
  if (!flags.GetBool("json")) {
    out << figures->plan << ": " << figures->frames << " keyframes in " << figures->rooms << " rooms, classifier right "
        << classifier.accuracy << " of the frames\n"
        << std::fixed << std::setprecision(3) << "  maximum likelihood per frame: " << ml << "\n"
        << "  Bayesian filter (stay " << filter.stay_probability << "): " << filtered << " (" << std::setprecision(1)
        << 100.0 * (filtered - ml) << " points better)\n"
        << std::setprecision(3) << "  places labelled right at the end: " << Share(figures->places_right, figures->rooms)
        << std::defaultfloat << "\n";
  }
  cli::JsonWriter json;
  json.BeginObject()
      .Field("plan", figures->plan)
      .Field("seed", seed)
      .Field("frames", static_cast<uint64_t>(figures->frames))
      .Field("rooms", static_cast<uint64_t>(figures->rooms))
      .Field("accuracy", classifier.accuracy)
      .Field("stay", filter.stay_probability)
      .Field("ml_accuracy", ml)
      .Field("filtered_accuracy", filtered)
      .Field("gain_points", 100.0 * (filtered - ml))
      .Field("final_place_accuracy", Share(figures->places_right, figures->rooms))
      .EndObject();
  out << json.str() << "\n";
  return kExitOk;
}

}  // namespace placegraph::eval
