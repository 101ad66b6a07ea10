#pragma once
// Particle resampling: which particles survive, by index, given normalised weights. The
// landmark FastSLAM and the GMapping filter share it.
#include <random>
#include <string>
#include <vector>

namespace slamnav {

// The thesis's Algorithm 3: N independent draws from the weights.
std::vector<size_t> resample_multinomial(const std::vector<double>& weights, std::mt19937& rng);
// One random offset, N evenly spaced pointers: lower variance, O(N).
std::vector<size_t> resample_low_variance(const std::vector<double>& weights, std::mt19937& rng);
// N_eff = 1 / sum(w^2) of normalised weights.
double effective_sample_size(const std::vector<double>& weights);

}  // namespace slamnav
