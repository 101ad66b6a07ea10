#include "slamnav/common/percentile.hpp"

#include <algorithm>
#include <cstddef>

namespace slamnav {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const double rank = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1) + 0.5;
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(rank));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace slamnav
