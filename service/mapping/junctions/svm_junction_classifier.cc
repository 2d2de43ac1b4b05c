#include "service/mapping/junctions/svm_junction_classifier.h"

#include <cmath>
#include <set>
#include <string>
#include <system_error>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "service/mapping/junctions/rbf_svm.h"

namespace placegraph::mapping::junctions {
namespace {

constexpr char kSignatureNode[] = "placegraph_junction_signature";
constexpr char kSvmNode[] = "opencv_ml_svm";
constexpr int kMaxType = static_cast<int>(core::JunctionType::kCross);

bool IsType(int label) { return label >= 0 && label <= kMaxType; }

}  // namespace

struct SvmJunctionClassifier::Model {
  cv::Ptr<cv::ml::SVM> svm;
};

Status SvmParameters::Validate() const {
  if (!(std::isfinite(c) && c > 0.0)) return InvalidArgument("svm: C must be finite and > 0");
  if (!(std::isfinite(gamma) && gamma > 0.0)) return InvalidArgument("svm: gamma must be finite and > 0");
  return Status::Ok();
}

SvmJunctionClassifier::SvmJunctionClassifier(std::unique_ptr<Model> model, const ScanSignatureOptions& signature,
                                             const SvmParameters& parameters)
    : model_(std::move(model)), signature_(signature), parameters_(parameters) {}

SvmJunctionClassifier::~SvmJunctionClassifier() = default;

Result<std::unique_ptr<SvmJunctionClassifier>> SvmJunctionClassifier::Train(
    const std::vector<LabelledSignature>& samples, const ScanSignatureOptions& signature,
    const SvmParameters& parameters) {
  if (Status s = signature.Validate(); !s.ok()) return s;
  if (Status s = parameters.Validate(); !s.ok()) return s;
  const int bins = signature.num_bins;
  cv::Mat features(static_cast<int>(samples.size()), bins, CV_32F);
  cv::Mat labels(static_cast<int>(samples.size()), 1, CV_32S);
  std::set<int> classes;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].signature.size() != static_cast<size_t>(bins)) {
      return InvalidArgument("svm: sample " + std::to_string(i) + " has " +
                             std::to_string(samples[i].signature.size()) + " bins, not N_b = " + std::to_string(bins));
    }
    std::copy(samples[i].signature.begin(), samples[i].signature.end(), features.ptr<float>(static_cast<int>(i)));
    if (!IsType(static_cast<int>(samples[i].type))) return InvalidArgument("svm: sample " + std::to_string(i) + " has no junction type");
    labels.at<int>(static_cast<int>(i)) = static_cast<int>(samples[i].type);
    classes.insert(static_cast<int>(samples[i].type));
  }
  if (classes.size() < 2) return InvalidArgument("svm: training needs samples of at least two classes");
  try {
    auto model = std::make_unique<Model>();
    model->svm = CreateRbfSvm(parameters.c, parameters.gamma);
    if (!model->svm->train(features, cv::ml::ROW_SAMPLE, labels)) return Internal("svm: OpenCV training failed");
    return std::unique_ptr<SvmJunctionClassifier>(new SvmJunctionClassifier(std::move(model), signature, parameters));
  } catch (const cv::Exception& e) {
    return Internal(std::string("svm: OpenCV training failed: ") + e.what());
  }
}

Status SvmJunctionClassifier::Save(const std::filesystem::path& path) const {
  try {
    cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
    if (!fs.isOpened()) return Unavailable("svm: cannot write " + path.string());
    const ScanSignatureOptions& s = signature_;
    fs << kSignatureNode << "{";
    fs << "min_quality" << s.min_quality << "sector_min_deg" << s.sector_min_deg << "sector_max_deg"
       << s.sector_max_deg << "num_bins" << s.num_bins << "range_normaliser_m" << s.range_normaliser_m
       << "binary_free_m" << s.binary_free_m << "min_range_m" << s.min_range_m << "min_usable_fraction"
       << s.min_usable_fraction << "min_usable_beams" << s.min_usable_beams << "feature"
       << (s.feature == SignatureFeature::kAnalog ? "analog" : "binary");
    fs << "}";
    fs << kSvmNode << "{";
    model_->svm->write(fs);
    fs << "}";
    fs.release();
    return Status::Ok();
  } catch (const cv::Exception& e) {
    return Unavailable("svm: cannot write " + path.string() + ": " + e.what());
  }
}

Result<std::unique_ptr<SvmJunctionClassifier>> SvmJunctionClassifier::Load(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return NotFound("svm: no model file " + path.string());
  const std::string where = "svm: " + path.string() + ": ";
  try {
    cv::FileStorage fs(path.string(), cv::FileStorage::READ);
    if (!fs.isOpened()) return InvalidArgument(where + "not an OpenCV FileStorage file");
    const cv::FileNode node = fs[kSignatureNode];
    if (node.empty() || !node.isMap()) return InvalidArgument(where + std::string("no ") + kSignatureNode);
    ScanSignatureOptions s;
    node["min_quality"] >> s.min_quality;
    node["sector_min_deg"] >> s.sector_min_deg;
    node["sector_max_deg"] >> s.sector_max_deg;
    node["num_bins"] >> s.num_bins;
    node["range_normaliser_m"] >> s.range_normaliser_m;
    node["binary_free_m"] >> s.binary_free_m;
    node["min_range_m"] >> s.min_range_m;
    node["min_usable_fraction"] >> s.min_usable_fraction;
    node["min_usable_beams"] >> s.min_usable_beams;
    std::string feature;
    node["feature"] >> feature;
    if (feature != "analog" && feature != "binary") return InvalidArgument(where + "feature must be analog or binary");
    s.feature = feature == "analog" ? SignatureFeature::kAnalog : SignatureFeature::kBinary;
    if (Status st = s.Validate(); !st.ok()) return InvalidArgument(where + st.message());

    const cv::FileNode svm_node = fs[kSvmNode];
    if (svm_node.empty()) return InvalidArgument(where + std::string("no ") + kSvmNode);
    auto model = std::make_unique<Model>();
    model->svm = cv::ml::SVM::create();
    model->svm->read(svm_node);
    if (!model->svm->isTrained() || model->svm->getVarCount() != s.num_bins) {
      return InvalidArgument(where + "the SVM is not trained on N_b = " + std::to_string(s.num_bins) + " features");
    }
    const SvmParameters parameters{model->svm->getC(), model->svm->getGamma()};
    return std::unique_ptr<SvmJunctionClassifier>(new SvmJunctionClassifier(std::move(model), s, parameters));
  } catch (const cv::Exception& e) {
    return InvalidArgument(where + e.what());
  }
}

Result<core::JunctionType> SvmJunctionClassifier::Classify(const core::Scan& scan) const {
  Result<std::vector<float>> signature = ScanSignature(scan, signature_);
  if (!signature.ok()) return signature.status();
  return ClassifySignature(*signature);
}

Result<core::JunctionType> SvmJunctionClassifier::ClassifySignature(std::span<const float> signature) const {
  if (signature.size() != static_cast<size_t>(signature_.num_bins)) {
    return InvalidArgument("svm: a signature of " + std::to_string(signature.size()) + " bins, the model takes N_b = " +
                           std::to_string(signature_.num_bins));
  }
  try {
    const cv::Mat row(1, signature_.num_bins, CV_32F, const_cast<float*>(signature.data()));
    const int label = static_cast<int>(std::lround(model_->svm->predict(row)));
    if (!IsType(label)) return Internal("svm: the model predicted class " + std::to_string(label));
    return static_cast<core::JunctionType>(label);
  } catch (const cv::Exception& e) {
    return Internal(std::string("svm: OpenCV prediction failed: ") + e.what());
  }
}

int SvmJunctionClassifier::support_vector_count() const { return model_->svm->getSupportVectors().rows; }

}  // namespace placegraph::mapping::junctions
