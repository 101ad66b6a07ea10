#include "simple_slam.hpp"

namespace slamnav::landmarks {

Estimate SimpleSlam::update(const std::vector<Observation>& observations) {
  pose_ = pose_ * take_increment();
  Estimate e;
  e.associations.assign(observations.size(), -1);
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  int matched = 0;
  std::vector<bool> is_new(observations.size(), true);
  const double reach2 = config_.simple_association * config_.simple_association;
  for (size_t i = 0; i < observations.size(); ++i) {
    const Eigen::Vector2d seen = landmark_position(pose_, observations[i]);
    double best = reach2;
    for (const auto& l : landmarks_) {
      const double d2 = (l.mean - seen).squaredNorm();
      if (d2 <= best) {
        best = d2;
        e.associations[i] = l.id;
      }
    }
    if (e.associations[i] < 0) continue;
    is_new[i] = false;
    offset += landmarks_[static_cast<size_t>(e.associations[i])].mean - seen;
    ++matched;
  }
  if (matched > 0) {
    pose_.x += offset.x() / matched;
    pose_.y += offset.y() / matched;
  }
  for (size_t i = 0; i < observations.size(); ++i) {
    if (!is_new[i]) continue;
    Landmark l;
    l.mean = landmark_position(pose_, observations[i]);
    l.id = static_cast<int>(landmarks_.size());
    e.associations[i] = l.id;
    landmarks_.push_back(l);
  }
  e.pose = pose_;
  return e;
}

}  // namespace slamnav::landmarks
