#pragma once
// One rank rule for every figure (offline runner summaries, benchmarks): the sample at rank
// round(p * (n - 1)) of the sorted values, so p = 0 is the least, p = 1 the largest and
// p = 0.5 the middle (the upper one of two). 0 for no samples.
#include <vector>

namespace slamnav {

double percentile(std::vector<double> values, double p);
inline double median(std::vector<double> values) {
  return percentile(std::move(values), 0.5);
}

}  // namespace slamnav
