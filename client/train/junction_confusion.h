// The confusion matrix of junction classes and the paper's two figures from it (§5, Table 2):
// overall accuracy, and accuracy between junction classes with the NONE row and column removed.
#ifndef PLACEGRAPH_CLIENT_TRAIN_JUNCTION_CONFUSION_H_
#define PLACEGRAPH_CLIENT_TRAIN_JUNCTION_CONFUSION_H_

#include <array>
#include <ostream>

#include "client/train/junction_class_names.h"
#include "service/core/queries.h"

namespace placegraph::train {

class JunctionConfusion {
 public:
  void Add(core::JunctionType truth, core::JunctionType predicted);
  void Merge(const JunctionConfusion& other);

  int count(core::JunctionType truth, core::JunctionType predicted) const;
  int total() const;
  int truth_total(core::JunctionType truth) const;
  // Share on the diagonal; 0 when empty.
  double Accuracy() const;
  // The same over scans whose truth and prediction are both junctions (the paper's "without
  // considering No-Node class"): confusions between END, T, L and CROSS only; 0 when empty.
  double AccuracyWithoutNone() const;

  // Rows are the truth, columns the prediction, in kAllJunctionClasses order.
  void PrintTable(std::ostream& out) const;

 private:
  std::array<std::array<int, kJunctionClasses>, kJunctionClasses> counts_{};
};

}  // namespace placegraph::train

#endif  // PLACEGRAPH_CLIENT_TRAIN_JUNCTION_CONFUSION_H_
