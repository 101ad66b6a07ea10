#include "slamnav/common/resampling.hpp"

#include <algorithm>

namespace slamnav {

std::vector<size_t> resample_multinomial(const std::vector<double>& weights, std::mt19937& rng) {
  std::vector<double> cumulative(weights.size());
  double sum = 0.0;
  for (size_t i = 0; i < weights.size(); ++i) cumulative[i] = sum += weights[i];
  std::uniform_real_distribution<double> u(0.0, sum);
  std::vector<size_t> out(weights.size());
  for (auto& k : out) {
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u(rng));
    k = std::min(weights.size() - 1, static_cast<size_t>(it - cumulative.begin()));
  }
  return out;
}

std::vector<size_t> resample_low_variance(const std::vector<double>& weights, std::mt19937& rng) {
  const size_t n = weights.size();
  double sum = 0.0;
  for (double w : weights) sum += w;
  const double step = sum / static_cast<double>(n);
  std::uniform_real_distribution<double> u(0.0, step);
  double pointer = u(rng), cumulative = weights[0];
  std::vector<size_t> out(n);
  size_t i = 0;
  for (size_t k = 0; k < n; ++k) {
    while (pointer > cumulative && i + 1 < n) cumulative += weights[++i];
    out[k] = i;
    pointer += step;
  }
  return out;
}

double effective_sample_size(const std::vector<double>& weights) {
  double s = 0.0;
  for (double w : weights) s += w * w;
  return s > 0.0 ? 1.0 / s : 0.0;
}

}  // namespace slamnav
