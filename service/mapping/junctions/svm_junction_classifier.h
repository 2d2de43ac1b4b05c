// The RBF SVM junction classifier on the scan signature (lidar-signature-node-classification
// §3.1, §5): trained by placegraph-train-junctions, loaded by the daemon's junction layer.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SVM_JUNCTION_CLASSIFIER_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SVM_JUNCTION_CLASSIFIER_H_

#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/status.h"
#include "service/mapping/junctions/junction_classifier_interface.h"
#include "service/mapping/junctions/scan_signature.h"

namespace placegraph::mapping::junctions {

struct SvmParameters {
  double c = 5.0;      // C, the regularisation parameter (§5: C = 5 at N_b = 50)
  double gamma = 1.0;  // γ of the RBF kernel exp(-γ |x - y|²) (§5: γ = 1)

  // Names the broken rule: both finite and > 0.
  Status Validate() const;
};

// One training sample: a signature made with the classifier's ScanSignatureOptions.
struct LabelledSignature {
  std::vector<float> signature;
  core::JunctionType type = core::JunctionType::kNone;
};

class SvmJunctionClassifier final : public JunctionClassifierInterface {
 public:
  ~SvmJunctionClassifier() override;

  // A C-SVC with an RBF kernel trained on `samples` (every signature num_bins long, at least two
  // classes). InvalidArgument for bad options or samples; Internal when OpenCV fails.
  static Result<std::unique_ptr<SvmJunctionClassifier>> Train(const std::vector<LabelledSignature>& samples,
                                                              const ScanSignatureOptions& signature,
                                                              const SvmParameters& parameters);

  // Reads a model Save wrote (OpenCV FileStorage: .yml, .yml.gz, .xml). NotFound when the file
  // does not exist, InvalidArgument when it holds no valid model.
  static Result<std::unique_ptr<SvmJunctionClassifier>> Load(const std::filesystem::path& path);

  // Writes the SVM and the signature options it was trained with (".gz" compresses).
  // Unavailable when the file cannot be written.
  Status Save(const std::filesystem::path& path) const;

  // The signature of `scan` (the errors of ScanSignature), then its class. Any thread.
  Result<core::JunctionType> Classify(const core::Scan& scan) const override;

  // The class of a ready signature; InvalidArgument when its length is not num_bins. Any thread.
  Result<core::JunctionType> ClassifySignature(std::span<const float> signature) const;

  const ScanSignatureOptions& signature_options() const { return signature_; }
  const SvmParameters& parameters() const { return parameters_; }
  int support_vector_count() const;

 private:
  struct Model;  // the OpenCV SVM, kept out of this header
  SvmJunctionClassifier(std::unique_ptr<Model> model, const ScanSignatureOptions& signature,
                        const SvmParameters& parameters);

  std::unique_ptr<Model> model_;
  ScanSignatureOptions signature_;
  SvmParameters parameters_;
};

}  // namespace placegraph::mapping::junctions

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_SVM_JUNCTION_CLASSIFIER_H_
