// placegraph-eval edge-objects: a simulated fleet's edge objects mapped in-process through the
// daemon's own junction mapper (sample order, junction layer, edge-object layer) once per
// association rule (ours and the paper's r1..r8 SVM, trained on another seed's run), scored
// against the simulator's true object of every detection and true object positions.
#ifndef PLACEGRAPH_CLIENT_EVAL_EDGE_OBJECT_EVALUATION_H_
#define PLACEGRAPH_CLIENT_EVAL_EDGE_OBJECT_EVALUATION_H_

#include <filesystem>
#include <string>
#include <vector>

#include "client/eval/edge_object_scorer.h"
#include "client/eval/eval_run.h"
#include "client/sim/world.h"
#include "service/core/status.h"
#include "service/mapping/edge_objects/edge_object_options.h"
#include "service/mapping/edge_objects/svm_track_association.h"

namespace placegraph::eval {

struct EdgeObjectEvaluationOptions {
  RunOptions run;                                   // the mapped fleet (3 robots); the command sets the profile
  uint64_t training_seed_offset = 1000;             // the SVM learns on the run of seed + this
  size_t max_training_pairings = 6000;              // pairings the SVM trains on (all of one object, the rest spread)
  mapping::edge_objects::EdgeObjectOptions objects; // the estimator as the daemon runs it
  mapping::edge_objects::TrackSvmParameters svm;
  double match_radius_m = 1.0;                      // a stored object this close to a true one of its class found it
  std::filesystem::path junction_model;             // the laser classifier (default: the shipped model)
  std::filesystem::path save_svm;                   // when set: the trained SVM is written here

  EdgeObjectEvaluationOptions();
  // Names the broken rule: each part valid, radius > 0, pairings >= 2.
  Status Validate() const;
};

struct AssociationScore {
  std::string name;         // "gated_bearing", "svm"
  LinkScore links;
  PositionScore positions;
  size_t tracks = 0;        // tracks that ended
};

struct EdgeObjectEvaluation {
  std::vector<AssociationScore> rules;  // ours first
  size_t training_pairings = 0;
  size_t keyframes = 0;
  size_t corridor_edges = 0;
  size_t true_objects = 0;   // in the plan
  std::string best;          // the rule with the lower median position error among those with links
};

// Errors: invalid options, the simulator's, the classifier's, the SVM's.
Result<EdgeObjectEvaluation> EvaluateEdgeObjects(const sim::World& world, const EdgeObjectEvaluationOptions& options);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_EDGE_OBJECT_EVALUATION_H_
