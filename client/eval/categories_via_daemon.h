// placegraph-eval categories --via-daemon: a simulated fleet whose robots send a scene classifier's
// vector with each keyframe, all publishing at once into a real placegraphd; scores the daemon's
// place labels (the MAP category of each place's filtered vectors) against per-frame maximum
// likelihood on the same vectors.
#ifndef PLACEGRAPH_CLIENT_EVAL_CATEGORIES_VIA_DAEMON_H_
#define PLACEGRAPH_CLIENT_EVAL_CATEGORIES_VIA_DAEMON_H_

#include <cstddef>
#include <cstdint>
#include <string>

#include "client/eval/daemon_mapping.h"
#include "client/sim/category_vectors.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::eval {

struct DaemonCategoryFigures {
  std::string plan;
  size_t frames = 0;         // vectors sent (keyframes in a room of a listed category)
  size_t ml_right = 0;       // frames whose own largest entry is the true category
  size_t labelled_right = 0;  // frames whose place the daemon labels with the frame's true category
  size_t places = 0;          // live places the daemon labelled from vectors
  size_t places_right = 0;    // ... whose label is the true category of most of their frames
};

// Errors: the run's, the daemon's (MapThroughDaemon).
Result<DaemonCategoryFigures> EvaluateCategoriesViaDaemon(const sim::World& world, uint64_t seed, int robots,
                                                          const sim::CategoryVectorOptions& classifier,
                                                          const DaemonRunOptions& daemon);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_CATEGORIES_VIA_DAEMON_H_
