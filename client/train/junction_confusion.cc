#include "client/train/junction_confusion.h"

#include <iomanip>

namespace placegraph::train {
namespace {

size_t Index(core::JunctionType t) { return static_cast<size_t>(t); }

}  // namespace

void JunctionConfusion::Add(core::JunctionType truth, core::JunctionType predicted) {
  ++counts_[Index(truth)][Index(predicted)];
}

void JunctionConfusion::Merge(const JunctionConfusion& other) {
  for (size_t t = 0; t < counts_.size(); ++t) {
    for (size_t p = 0; p < counts_.size(); ++p) counts_[t][p] += other.counts_[t][p];
  }
}

int JunctionConfusion::count(core::JunctionType truth, core::JunctionType predicted) const {
  return counts_[Index(truth)][Index(predicted)];
}

int JunctionConfusion::truth_total(core::JunctionType truth) const {
  int n = 0;
  for (const int c : counts_[Index(truth)]) n += c;
  return n;
}

int JunctionConfusion::total() const {
  int n = 0;
  for (const core::JunctionType t : kAllJunctionClasses) n += truth_total(t);
  return n;
}

double JunctionConfusion::Accuracy() const {
  int right = 0;
  for (size_t t = 0; t < counts_.size(); ++t) right += counts_[t][t];
  const int n = total();
  return n == 0 ? 0.0 : static_cast<double>(right) / n;
}

double JunctionConfusion::AccuracyWithoutNone() const {
  int right = 0, n = 0;
  for (size_t t = 1; t < counts_.size(); ++t) {
    for (size_t p = 1; p < counts_.size(); ++p) {
      n += counts_[t][p];
      right += t == p ? counts_[t][p] : 0;
    }
  }
  return n == 0 ? 0.0 : static_cast<double>(right) / n;
}

void JunctionConfusion::PrintTable(std::ostream& out) const {
  out << std::setw(12) << "truth \\ got";
  for (const core::JunctionType p : kAllJunctionClasses) out << std::setw(7) << JunctionClassName(p);
  out << std::setw(8) << "total" << "\n";
  for (const core::JunctionType t : kAllJunctionClasses) {
    out << std::setw(12) << JunctionClassName(t);
    for (const core::JunctionType p : kAllJunctionClasses) out << std::setw(7) << count(t, p);
    out << std::setw(8) << truth_total(t) << "\n";
  }
}

}  // namespace placegraph::train
