#include "client/eval/categories_via_daemon.h"

#include <algorithm>
#include <map>
#include <vector>

#include "client/eval/eval_run.h"

namespace placegraph::eval {

Result<DaemonCategoryFigures> EvaluateCategoriesViaDaemon(const sim::World& world, uint64_t seed, int robots,
                                                          const sim::CategoryVectorOptions& classifier,
                                                          const DaemonRunOptions& daemon) {
  RunOptions run_options;
  run_options.seed = seed;
  run_options.robots = robots;
  run_options.map_id = "categories";
  run_options.category_vectors = classifier;
  auto run = SimulateEvalRun(world, run_options);
  if (!run.ok()) return run.status();
  auto map = MapThroughDaemon(*run, daemon);
  if (!map.ok()) return map.status();
  const std::vector<std::string> names = core::DefaultPlaceCategories();
  std::map<uint64_t, const core::PlaceInfo*> live;
  for (const core::PlaceInfo& p : map->places) {
    if (p.merged_into_id == 0) live[p.place_id] = &p;
  }
  DaemonCategoryFigures figures;
  figures.plan = run->world_name;
  std::map<uint64_t, std::vector<size_t>> truths_of_place;
  for (const RunSample& sample : run->samples) {
    const auto* v = std::get_if<core::CategoryVector>(&sample);
    if (v == nullptr) continue;
    const core::KeyframeRef keyframe{v->robot_id, v->keyframe_id};
    const size_t truth = run->true_categories.at(keyframe);
    const size_t ml = static_cast<size_t>(std::max_element(v->probabilities.begin(), v->probabilities.end()) -
                                          v->probabilities.begin());
    ++figures.frames;
    figures.ml_right += ml == truth ? 1 : 0;
    const auto place = map->map.place_of.find(keyframe);
    if (place == map->map.place_of.end()) continue;  // in no place: labelled nothing
    const auto info = live.find(place->second);
    if (info == live.end()) continue;
    figures.labelled_right += info->second->category == names[truth] ? 1 : 0;
    truths_of_place[place->second].push_back(truth);
  }
  for (const auto& [id, truths] : truths_of_place) {
    if (live.at(id)->category_vectors == 0) continue;
    std::vector<size_t> votes(names.size(), 0);
    for (size_t t : truths) ++votes[t];
    const size_t majority = static_cast<size_t>(std::max_element(votes.begin(), votes.end()) - votes.begin());
    ++figures.places;
    figures.places_right += live.at(id)->category == names[majority] ? 1 : 0;
  }
  return figures;
}

}  // namespace placegraph::eval
