// How often a place's category guess names its room's true category, over the places the
// Table I scorer matched to a room (its TPs). placegraph-eval prints it beside precision and recall.
#ifndef PLACEGRAPH_CLIENT_EVAL_CATEGORY_SCORER_H_
#define PLACEGRAPH_CLIENT_EVAL_CATEGORY_SCORER_H_

#include <cstdint>
#include <map>
#include <string>

#include "client/eval/place_scorer.h"

namespace placegraph::eval {

struct CategoryScore {
  int64_t judged = 0;     // TP nodes whose room has a known category
  int64_t right = 0;      // of those, guessed that category
  int64_t unknown = 0;    // of those, guessed nothing ("")
  double accuracy = 0.0;  // right / judged (0 when none judged); an empty guess counts wrong
};

// `category_of`: live place -> guess; `room_categories`: room label -> true category.
CategoryScore ScoreCategories(const PlaceScore& score, const std::map<uint64_t, std::string>& category_of,
                              const std::map<uint32_t, std::string>& room_categories);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_CATEGORY_SCORER_H_
