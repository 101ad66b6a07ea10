#include <algorithm>
#include <cmath>

#include "prefilter.hpp"
#include "scan_matcher.hpp"

namespace slamnav::mapper {

SearchWindow recovery_window(const RecoveryConfig& config) {
  return {config.window_xy, config.window_theta, config.step_xy, config.step_theta, config.points};
}

Pose2 correlative_search(const ScanMap& map, const std::vector<Eigen::Vector2d>& points,
                         const Pose2& guess, const SearchWindow& config) {
  const std::vector<Eigen::Vector2d> subset = evenly_thinned(points, config.points);
  const double sigma2 =
      std::max(2.0 * map.resolution() * map.resolution(), config.step_xy * config.step_xy);
  const int nxy = static_cast<int>(std::floor(config.xy / config.step_xy));
  const int nth = static_cast<int>(std::floor(config.theta / config.step_theta));
  Pose2 best = guess;
  double best_score = -1.0;
  std::vector<Eigen::Vector2d> rotated(subset.size());
  for (int k = -nth; k <= nth; ++k) {
    const double theta = guess.theta + k * config.step_theta;
    const Eigen::Matrix2d rot = Pose2(0, 0, theta).rotation();
    for (size_t i = 0; i < subset.size(); ++i) rotated[i] = rot * subset[i];
    for (int iy = -nxy; iy <= nxy; ++iy) {
      for (int ix = -nxy; ix <= nxy; ++ix) {
        const Eigen::Vector2d t{guess.x + ix * config.step_xy, guess.y + iy * config.step_xy};
        double score = 0.0;
        for (const auto& p : rotated) {
          const Eigen::Vector2d w = p + t;
          if (const ReferencePoint* ref = map.nearest(w))
            score += std::exp(-(w - ref->position).squaredNorm() / sigma2);
        }
        if (score > best_score) {
          best_score = score;
          best = Pose2(t.x(), t.y(), wrap_angle(theta));
        }
      }
    }
  }
  return best;
}

}  // namespace slamnav::mapper
