#include "service/mapping/edge_objects/svm_track_association.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <system_error>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "service/mapping/junctions/rbf_svm.h"

namespace placegraph::mapping::edge_objects {

namespace {

constexpr char kVectorNode[] = "placegraph_tracking_vector";
constexpr char kSvmNode[] = "opencv_ml_svm";

}  // namespace

struct SvmTrackAssociation::Model {
  cv::Ptr<cv::ml::SVM> svm;
  std::array<float, 8> mean{}, spread{};
  float sign = 1;  // OpenCV's raw decision value is negative on one label or the other: made positive for "same"

  cv::Mat Row(const TrackingVector& r) const {
    cv::Mat row(1, 8, CV_32F);
    for (int k = 0; k < 8; ++k) row.at<float>(0, k) = (r[k] - mean[k]) / spread[k];
    return row;
  }
};

Status TrackSvmParameters::Validate() const {
  if (!(std::isfinite(c) && c > 0)) return InvalidArgument("track svm: C must be finite and > 0");
  if (!(std::isfinite(gamma) && gamma > 0)) return InvalidArgument("track svm: gamma must be finite and > 0");
  return Status::Ok();
}

SvmTrackAssociation::SvmTrackAssociation(std::unique_ptr<Model> model, const EdgeObjectOptions& options)
    : model_(std::move(model)), options_(options) {}

SvmTrackAssociation::~SvmTrackAssociation() = default;

Result<std::unique_ptr<SvmTrackAssociation>> SvmTrackAssociation::Train(const std::vector<LabelledPairing>& pairings,
                                                                        const TrackSvmParameters& parameters,
                                                                        const EdgeObjectOptions& options) {
  if (Status s = parameters.Validate(); !s.ok()) return s;
  if (Status s = options.Validate(); !s.ok()) return s;
  size_t positives = 0;
  for (const LabelledPairing& p : pairings) positives += p.same_object;
  if (positives == 0 || positives == pairings.size()) {
    return InvalidArgument("track svm: training needs pairings of one object and of two");
  }
  auto model = std::make_unique<Model>();
  const double n = static_cast<double>(pairings.size());
  for (int k = 0; k < 8; ++k) {
    double sum = 0, squares = 0;
    for (const LabelledPairing& p : pairings) {
      sum += p.r[k];
      squares += double{p.r[k]} * p.r[k];
    }
    const double mean = sum / n;
    model->mean[k] = static_cast<float>(mean);
    model->spread[k] = static_cast<float>(std::max(1e-6, std::sqrt(std::max(0.0, squares / n - mean * mean))));
  }
  cv::Mat features(static_cast<int>(pairings.size()), 8, CV_32F);
  cv::Mat labels(static_cast<int>(pairings.size()), 1, CV_32S);
  for (size_t i = 0; i < pairings.size(); ++i) {
    model->Row(pairings[i].r).copyTo(features.row(static_cast<int>(i)));
    labels.at<int>(static_cast<int>(i)) = pairings[i].same_object ? 1 : 0;
  }
  try {
    model->svm = junctions::CreateRbfSvm(parameters.c, parameters.gamma);
    if (!model->svm->train(features, cv::ml::ROW_SAMPLE, labels)) return Internal("track svm: OpenCV training failed");
    // Which way the raw decision points: its mean over the pairings of one object.
    double raw_same = 0;
    for (size_t i = 0; i < pairings.size(); ++i) {
      if (!pairings[i].same_object) continue;
      raw_same += model->svm->predict(features.row(static_cast<int>(i)), cv::noArray(), cv::ml::StatModel::RAW_OUTPUT);
    }
    model->sign = raw_same >= 0 ? 1.f : -1.f;
  } catch (const cv::Exception& e) {
    return Internal(std::string("track svm: OpenCV training failed: ") + e.what());
  }
  return std::unique_ptr<SvmTrackAssociation>(new SvmTrackAssociation(std::move(model), options));
}

Status SvmTrackAssociation::Save(const std::filesystem::path& path) const {
  try {
    cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
    if (!fs.isOpened()) return Unavailable("track svm: cannot write " + path.string());
    fs << kVectorNode << "{";
    fs << "mean" << std::vector<float>(model_->mean.begin(), model_->mean.end());
    fs << "spread" << std::vector<float>(model_->spread.begin(), model_->spread.end());
    fs << "sign" << model_->sign;
    fs << "}";
    fs << kSvmNode << "{";
    model_->svm->write(fs);
    fs << "}";
    fs.release();
    return Status::Ok();
  } catch (const cv::Exception& e) {
    return Unavailable("track svm: cannot write " + path.string() + ": " + e.what());
  }
}

Result<std::unique_ptr<SvmTrackAssociation>> SvmTrackAssociation::Load(const std::filesystem::path& path,
                                                                       const EdgeObjectOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return NotFound("track svm: no model file " + path.string());
  const std::string where = "track svm: " + path.string() + ": ";
  try {
    cv::FileStorage fs(path.string(), cv::FileStorage::READ);
    if (!fs.isOpened()) return InvalidArgument(where + "not an OpenCV FileStorage file");
    const cv::FileNode vector = fs[kVectorNode];
    const cv::FileNode svm = fs[kSvmNode];
    if (vector.empty() || svm.empty()) return InvalidArgument(where + "no tracking vector model");
    std::vector<float> mean, spread;
    vector["mean"] >> mean;
    vector["spread"] >> spread;
    auto model = std::make_unique<Model>();
    vector["sign"] >> model->sign;
    if (mean.size() != 8 || spread.size() != 8) return InvalidArgument(where + "the normalisation is not of r1..r8");
    std::copy(mean.begin(), mean.end(), model->mean.begin());
    std::copy(spread.begin(), spread.end(), model->spread.begin());
    for (float x : model->spread) {
      if (!(x > 0)) return InvalidArgument(where + "a spread that is not > 0");
    }
    model->svm = cv::ml::SVM::create();
    model->svm->read(svm);
    if (!model->svm->isTrained() || model->svm->getVarCount() != 8) {
      return InvalidArgument(where + "the SVM is not trained on the 8 components of r");
    }
    return std::unique_ptr<SvmTrackAssociation>(new SvmTrackAssociation(std::move(model), options));
  } catch (const cv::Exception& e) {
    return InvalidArgument(where + e.what());
  }
}

bool SvmTrackAssociation::Accepts(const TrackingVector& r, double* confidence) const {
  const cv::Mat row = model_->Row(r);
  const float label = model_->svm->predict(row);
  if (confidence != nullptr) {
    *confidence = model_->sign * model_->svm->predict(row, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT);
  }
  return label > 0.5f;
}

std::vector<std::pair<size_t, size_t>> SvmTrackAssociation::Associate(const std::vector<TrackHead>& tracks,
                                                                      const std::vector<KeyframeMotion>& motions,
                                                                      const std::vector<SeenDetection>& detections) const {
  return GreedyPairs(tracks.size(), detections.size(), [&](size_t t, size_t d) -> std::optional<double> {
    const TrackingVector r =
        MakeTrackingVector(motions[t], tracks[t].last.detection, detections[d].detection, tracks[t].displacement_px);
    double confidence = 0;
    if (!Accepts(r, &confidence)) return std::nullopt;
    return -confidence;
  });
}

}  // namespace placegraph::mapping::edge_objects
