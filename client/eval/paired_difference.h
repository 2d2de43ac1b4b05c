// The mean of run-by-run differences between two configurations run on the same seeds, and its
// standard error: how far apart they are, and how much of that the seeds alone could make.
#ifndef PLACEGRAPH_CLIENT_EVAL_PAIRED_DIFFERENCE_H_
#define PLACEGRAPH_CLIENT_EVAL_PAIRED_DIFFERENCE_H_

#include <span>

namespace placegraph::eval {

struct PairedDifference {
  double mean_a = 0.0;          // of a[i]
  double mean_b = 0.0;          // of b[i]
  double mean = 0.0;            // of a[i] - b[i]
  double standard_error = 0.0;  // sample standard deviation of the differences / sqrt(n); 0 for n < 2
  int n = 0;
  // mean / standard_error; 0 when the standard error is 0 (every difference alike).
  double z() const { return standard_error > 0.0 ? mean / standard_error : 0.0; }
};

// `a` and `b` hold one value per seed, in the same seed order (asserted: same size).
PairedDifference Pair(std::span<const double> a, std::span<const double> b);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_PAIRED_DIFFERENCE_H_
