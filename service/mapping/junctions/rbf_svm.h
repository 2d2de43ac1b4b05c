// The C-SVC with an RBF kernel both SVMs of placegraph train (the junction classifier, the
// edge-object tracking association): one place for the kernel and the solver's stopping rule.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_RBF_SVM_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_RBF_SVM_H_

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

namespace placegraph::mapping::junctions {

// An untrained C-SVC, RBF kernel exp(-γ |x - y|²), regularisation C. May throw cv::Exception.
inline cv::Ptr<cv::ml::SVM> CreateRbfSvm(double c, double gamma) {
  cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::RBF);
  svm->setC(c);
  svm->setGamma(gamma);
  svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 100000, 1e-6));
  return svm;
}

}  // namespace placegraph::mapping::junctions

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_RBF_SVM_H_
