#include "fastslam.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "slamnav/common/resampling.hpp"

namespace slamnav::landmarks {
namespace {

double gaussian_likelihood(const Eigen::Vector2d& v, const Eigen::Matrix2d& s) {
  const double det = s.determinant();
  if (!(det > 0.0)) return 0.0;
  return std::exp(-0.5 * v.dot(s.inverse() * v)) / (2.0 * M_PI * std::sqrt(det));
}

// Observations farther than this from a landmark's mean are not worth a likelihood.
constexpr double kGate = 2.0;  // m

}  // namespace

LandmarkList& Particle::own_map() {
  if (map.use_count() > 1) map = std::make_shared<const LandmarkList>(*map);
  return const_cast<LandmarkList&>(*map);  // held by this particle alone now
}

FastSlam::FastSlam(const FilterConfig& config, int version)
    : config_(config),
      version_(version),
      motion_(config.motion),
      rng_(static_cast<unsigned>(config.seed)),
      particles_(static_cast<size_t>(config.particles)) {
  if (version != 1 && version != 2) throw std::invalid_argument("FastSLAM version must be 1 or 2");
}

FastSlam::Match FastSlam::associate(const Particle& p, const Observation& o,
                                    const Eigen::Matrix3d* pose_cov) const {
  Match best;
  const Eigen::Vector2d seen = landmark_position(p.pose, o);
  const LandmarkList& map = *p.map;
  const bool known = config_.association == "known";
  for (size_t j = 0; j < map.size(); ++j) {
    const Landmark& l = *map[j];
    if (known ? l.id != o.id : (l.mean - seen).squaredNorm() > kGate * kGate) continue;
    const Predicted pr = predict_observation(p.pose, l.mean);
    Eigen::Matrix2d s = pr.h_landmark * l.covariance * pr.h_landmark.transpose() + o.covariance;
    if (pose_cov) s += pr.h_pose * *pose_cov * pr.h_pose.transpose();
    const double lik = gaussian_likelihood(innovation(o, pr.z), s);
    if (known) return {static_cast<int>(j), lik};
    if (lik > best.likelihood) best = {static_cast<int>(j), lik};
  }
  if (known) return {-1, config_.new_landmark_likelihood};
  if (best.likelihood < config_.new_landmark_likelihood)
    return {-1, config_.new_landmark_likelihood};
  return best;
}

int FastSlam::add_landmark(Particle& p, const Observation& o) {
  auto l = std::make_shared<Landmark>();
  l->mean = landmark_position(p.pose, o);
  const Predicted pr = predict_observation(p.pose, l->mean);
  const Eigen::Matrix2d h_inv = pr.h_landmark.inverse();
  l->covariance = h_inv * o.covariance * h_inv.transpose();
  l->id = config_.association == "known" ? o.id : next_id_++;
  p.own_map().push_back(l);
  return l->id;
}

void FastSlam::update_landmark(Particle& p, int index, const Observation& o) {
  LandmarkList& map = p.own_map();
  auto l = std::make_shared<Landmark>(*map[static_cast<size_t>(index)]);  // copy on write
  const Predicted pr = predict_observation(p.pose, l->mean);
  const Eigen::Matrix2d s =
      pr.h_landmark * l->covariance * pr.h_landmark.transpose() + o.covariance;
  const Eigen::Matrix2d k = l->covariance * pr.h_landmark.transpose() * s.inverse();
  l->mean += k * innovation(o, pr.z);
  l->covariance = (Eigen::Matrix2d::Identity() - k * pr.h_landmark) * l->covariance;
  l->covariance = 0.5 * (l->covariance + l->covariance.transpose());
  ++l->seen;
  map[static_cast<size_t>(index)] = std::move(l);
}

void FastSlam::update_particle_v1(Particle& p, const Pose2& increment,
                                  const std::vector<Observation>& obs, std::vector<int>& ids) {
  p.pose = motion_.sample(p.pose, increment, rng_);
  for (size_t i = 0; i < obs.size(); ++i) {
    const Match m = associate(p, obs[i], nullptr);
    p.log_weight += std::log(std::max(1e-300, m.likelihood));
    if (m.index < 0) {
      ids[i] = add_landmark(p, obs[i]);
    } else {
      ids[i] = (*p.map)[static_cast<size_t>(m.index)]->id;
      update_landmark(p, m.index, obs[i]);
    }
  }
}

// The pose is drawn from a proposal that already includes this scan's observations of known
// landmarks: each one narrows the Gaussian (mean, cov) in turn, then one sample is drawn.
void FastSlam::update_particle_v2(Particle& p, const Pose2& increment,
                                  const std::vector<Observation>& obs, std::vector<int>& ids) {
  const Pose2 predicted = p.pose * increment;
  Eigen::Vector3d mean(predicted.x, predicted.y, predicted.theta);
  Eigen::Matrix3d cov = motion_.covariance(p.pose, increment) + Eigen::Matrix3d::Identity() * 1e-10;
  std::vector<Match> matches(obs.size());
  for (size_t i = 0; i < obs.size(); ++i) {
    Particle at_mean = p;
    at_mean.pose = Pose2(mean.x(), mean.y(), mean.z());
    matches[i] = associate(at_mean, obs[i], &cov);
    p.log_weight += std::log(std::max(1e-300, matches[i].likelihood));
    if (matches[i].index < 0) continue;
    const Landmark& l = *(*p.map)[static_cast<size_t>(matches[i].index)];
    const Predicted pr = predict_observation(at_mean.pose, l.mean);
    const Eigen::Matrix2d q =
        pr.h_landmark * l.covariance * pr.h_landmark.transpose() + obs[i].covariance;
    const Eigen::Matrix2d q_inv = q.inverse();
    const Eigen::Matrix3d info = pr.h_pose.transpose() * q_inv * pr.h_pose + cov.inverse();
    const Eigen::Matrix3d new_cov = info.inverse();
    mean += new_cov * pr.h_pose.transpose() * q_inv * innovation(obs[i], pr.z);
    mean.z() = wrap_angle(mean.z());
    cov = 0.5 * (new_cov + new_cov.transpose());
  }
  // Sample the pose from N(mean, cov).
  const Eigen::LLT<Eigen::Matrix3d> llt(cov);
  std::normal_distribution<double> gauss(0.0, 1.0);
  // One statement each: the order of a call's arguments is the compiler's, and a seed must
  // draw the same poses on every machine.
  const double n_theta = gauss(rng_);
  const double n_y = gauss(rng_);
  const double n_x = gauss(rng_);
  const Eigen::Vector3d n(n_x, n_y, n_theta);
  const Eigen::Vector3d x =
      mean +
      (llt.info() == Eigen::Success ? Eigen::Matrix3d(llt.matrixL()) : Eigen::Matrix3d::Zero()) * n;
  p.pose = Pose2(x.x(), x.y(), wrap_angle(x.z()));
  for (size_t i = 0; i < obs.size(); ++i) {
    if (matches[i].index < 0) {
      ids[i] = add_landmark(p, obs[i]);
    } else {
      ids[i] = (*p.map)[static_cast<size_t>(matches[i].index)]->id;
      update_landmark(p, matches[i].index, obs[i]);
    }
  }
}

Estimate FastSlam::update(const std::vector<Observation>& observations) {
  const Pose2 increment = take_increment();
  std::vector<int> ids(observations.size(), -1), best_ids;
  std::vector<std::vector<int>> all_ids(particles_.size());
  for (size_t k = 0; k < particles_.size(); ++k) {
    all_ids[k] = ids;
    if (version_ == 1) {
      update_particle_v1(particles_[k], increment, observations, all_ids[k]);
    } else {
      update_particle_v2(particles_[k], increment, observations, all_ids[k]);
    }
  }
  const size_t b = best();
  Estimate e;
  e.pose = particles_[b].pose;
  e.associations = all_ids[b];
  // The spread of the particles about the best one.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : particles_) {
    const Eigen::Vector3d d(p.pose.x - e.pose.x, p.pose.y - e.pose.y,
                            wrap_angle(p.pose.theta - e.pose.theta));
    cov += d * d.transpose();
  }
  e.covariance = cov / static_cast<double>(particles_.size()) + Eigen::Matrix3d::Identity() * 1e-8;
  if (!observations.empty()) resample();
  return e;
}

size_t FastSlam::best() const {
  size_t b = 0;
  for (size_t k = 1; k < particles_.size(); ++k) {
    if (particles_[k].log_weight > particles_[b].log_weight) b = k;
  }
  return b;
}

bool FastSlam::resample() {
  double most = -INFINITY;
  for (const auto& p : particles_) most = std::max(most, p.log_weight);
  std::vector<double> w(particles_.size());
  double sum = 0.0;
  for (size_t k = 0; k < w.size(); ++k) sum += w[k] = std::exp(particles_[k].log_weight - most);
  for (auto& x : w) x /= sum;
  if (config_.resampling == "neff" &&
      effective_sample_size(w) >= config_.neff_threshold * static_cast<double>(particles_.size())) {
    for (size_t k = 0; k < w.size(); ++k)
      particles_[k].log_weight = std::log(std::max(1e-300, w[k]));
    return false;
  }
  const auto chosen = config_.resampling == "multinomial" ? resample_multinomial(w, rng_)
                                                          : resample_low_variance(w, rng_);
  std::vector<Particle> next;
  next.reserve(particles_.size());
  for (const size_t k : chosen) {
    next.push_back(particles_[k]);  // shares the map: copied only when written
    next.back().log_weight = 0.0;
  }
  particles_ = std::move(next);
  ++resamples_;
  return true;
}

std::vector<Landmark> FastSlam::landmarks() const {
  std::vector<Landmark> out;
  for (const auto& l : *particles_[best()].map) out.push_back(*l);
  return out;
}

}  // namespace slamnav::landmarks
