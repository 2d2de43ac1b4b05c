// The paper's association (§3.2): the tracking vector r1..r8 of every same-class pairing,
// normalised, classified by an RBF SVM trained on pairings of known objects; of the pairings it
// accepts, the most confident go first. placegraph-eval trains and measures it against ours.
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_SVM_TRACK_ASSOCIATION_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_SVM_TRACK_ASSOCIATION_H_

#include <filesystem>
#include <memory>
#include <vector>

#include "service/core/status.h"
#include "service/mapping/edge_objects/edge_object_options.h"
#include "service/mapping/edge_objects/track_association_interface.h"
#include "service/mapping/edge_objects/tracking_vector.h"

namespace placegraph::mapping::edge_objects {

// One training pairing: its tracking vector and whether both detections are of one object.
struct LabelledPairing {
  TrackingVector r{};
  bool same_object = false;
};

struct TrackSvmParameters {
  double c = 10;     // C of the C-SVC
  double gamma = 0.5;  // γ of the RBF kernel on the normalised vector

  // Names the broken rule: both finite and > 0.
  Status Validate() const;
};

class SvmTrackAssociation final : public TrackAssociationInterface {
 public:
  ~SvmTrackAssociation() override;

  // Trains on `pairings` (both labels present). The vector is normalised by the training set's
  // mean and spread (§3.2: "similar ranges for each component"). InvalidArgument for bad
  // parameters or one-label samples; Internal when OpenCV fails.
  static Result<std::unique_ptr<SvmTrackAssociation>> Train(const std::vector<LabelledPairing>& pairings,
                                                            const TrackSvmParameters& parameters,
                                                            const EdgeObjectOptions& options);

  // Writes the SVM and the normalisation (OpenCV FileStorage; ".gz" compresses). Unavailable when
  // the file cannot be written.
  Status Save(const std::filesystem::path& path) const;
  // Reads what Save wrote: NotFound when there is no file, InvalidArgument when it holds no model.
  static Result<std::unique_ptr<SvmTrackAssociation>> Load(const std::filesystem::path& path,
                                                           const EdgeObjectOptions& options);

  // Whether the SVM takes `r` for one object, and how sure it is (larger: surer). Any thread.
  bool Accepts(const TrackingVector& r, double* confidence = nullptr) const;

  std::vector<std::pair<size_t, size_t>> Associate(const std::vector<TrackHead>& tracks,
                                                   const std::vector<KeyframeMotion>& motions,
                                                   const std::vector<SeenDetection>& detections) const override;

 private:
  struct Model;
  SvmTrackAssociation(std::unique_ptr<Model> model, const EdgeObjectOptions& options);

  std::unique_ptr<Model> model_;
  EdgeObjectOptions options_;
};

}  // namespace placegraph::mapping::edge_objects

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_SVM_TRACK_ASSOCIATION_H_
