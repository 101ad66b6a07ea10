#include "gmapping.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <future>
#include <thread>

#include <spdlog/spdlog.h>

#include "slamnav/common/resampling.hpp"

namespace slamnav::mapper {

// One pose of a particle's trajectory; particles copied by a resample share their past.
struct GmappingMapper::Node {
  Pose2 pose;
  long update = 0;
  std::shared_ptr<const Node> parent;
  Node(const Pose2& p, long u, std::shared_ptr<const Node> from)
      : pose(p), update(u), parent(std::move(from)) {}
  // Lets go of the chain one node at a time: a long run's trajectory would overflow the stack
  // as a recursion of destructors.
  ~Node() {
    std::shared_ptr<const Node> next = std::move(parent);
    while (next && next.use_count() == 1) {
      std::shared_ptr<const Node> after = std::move(const_cast<Node&>(*next).parent);
      next = std::move(after);
    }
  }
};

struct GmappingMapper::Particle {
  Pose2 pose;
  double log_weight = 0.0;        // since the last resample
  double total_log_weight = 0.0;  // since the start: picks the best particle
  PatchGrid map;
  std::shared_ptr<const Node> node;
  Particle(double resolution, double occupied_share) : map(resolution, occupied_share) {}
};

std::map<std::string, long> to_map(const GmappingCounts& c) {
  return {{"filter_updates", c.updates},
          {"filter_resamples", c.resamples},
          {"filter_matches_refused", c.matches_refused},
          {"filter_draws_refused", c.draws_refused}};
}

GmappingMapper::GmappingMapper(const MapperConfig& config, LiveMap live)
    : config_(config),
      live_(live),
      odometry_(config.odometry_buffer),
      rng_(static_cast<std::mt19937::result_type>(config.gmapping.seed)),
      empty_map_(drawn_map_config()) {
  if (live_ == LiveMap::kOn) live_map_.emplace(drawn_map_config());
}

MapConfig GmappingMapper::drawn_map_config() const {
  MapConfig c = config_.map;
  c.obstacle_hits = config_.gmapping.obstacle_hits;
  return c;
}

GmappingMapper::~GmappingMapper() = default;
GmappingMapper::GmappingMapper(GmappingMapper&&) noexcept = default;
GmappingMapper& GmappingMapper::operator=(GmappingMapper&&) noexcept = default;

void GmappingMapper::on_odometry(int64_t utime, const Pose2& odometry_pose) {
  odometry_.push(utime, odometry_pose);
}

template <class F>
void GmappingMapper::for_each_particle(const F& f) {
  const size_t n = particles_.size();
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const size_t threads = std::min<size_t>(
      n, config_.gmapping.threads > 0 ? static_cast<size_t>(config_.gmapping.threads) : cores);
  const auto run = [&f, n, threads](size_t t) {
    for (size_t i = t; i < n; i += threads) f(i);
  };
  std::vector<std::future<void>> others;
  for (size_t t = 1; t < threads; ++t) others.push_back(std::async(std::launch::async, run, t));
  run(0);
  for (auto& o : others) o.get();
}

ScanUpdate GmappingMapper::on_scan(const LaserScan& scan) {
  clock_.on_scan(scan.utime);
  const std::optional<Pose2> odometry = odometry_.at(scan.utime);
  Pose2 step;
  if (odometry && last_odometry_) {
    step = between(*last_odometry_, *odometry);
    // A scan stamped before the one before (carmen logs have some) is judged as repeated: the
    // odometry at its time still says how far the robot went.
    const int64_t dt_us = std::max<int64_t>(0, scan.utime - last_scan_utime_);
    if (!possible_odometry_step(step, dt_us, config_, clock_.broken())) {
      spdlog::warn("odometry step of {:.3f} m, {:.3f} rad is impossible: not used",
                   step.translation().norm(), step.theta);
      step = Pose2();
    }
  }
  if (odometry) last_odometry_ = odometry;
  last_scan_utime_ = scan.utime;
  const bool first = particles_.empty();
  const Pose2 prior =
      first ? config_.initial() : particles_[best()].node->pose * since_update_ * step;
  // As GMapping, each particle draws its motion at every scan: the noise of many short steps
  // adds up to less than that of one long one.
  const Eigen::Vector3d sigma = motion_sigma(step);
  for (auto& p : particles_) p.pose = sample_motion(p.pose, step, sigma);
  motion_variance_ += sigma.cwiseAbs2();
  since_update_ = since_update_ * step;
  linear_ += step.translation().norm();
  angular_ += std::abs(wrap_angle(step.theta));
  // Without odometry nothing says the robot moved: every scan is an update.
  const bool due = first || !odometry || linear_ >= config_.gmapping.linear_update ||
                   angular_ >= config_.gmapping.angular_update;
  if (due) {
    // Only updates use the scan's points: scans between them are placed by odometry alone.
    auto drawn = std::make_shared<DrawnScan>();
    drawn->sensor = scan.sensor_pose.translation();
    drawn->points = scan_points(scan, odometry_, config_);
    const RangeScan range =
        make_range_scan(drawn->sensor, drawn->points, config_.map.resolution, config_.gmapping);
    update_scans_.push_back(std::move(drawn));
    if (first) {
      start(range);
    } else {
      update(range, since_update_);
    }
    since_update_ = Pose2();
    motion_variance_.setZero();
    linear_ = angular_ = 0.0;
    if (live_ == LiveMap::kOn) draw_live();
  }
  scans_.push_back({filter_counts_.updates - 1, since_update_});
  ScanUpdate u = scan_update(scan, prior, due);
  if (clock_.broken()) ++counts_.clock_broken;
  if (u.matched) {
    ++counts_.matched;
  } else {
    ++counts_.poor;
  }
  return u;
}

ScanUpdate GmappingMapper::scan_update(const LaserScan& scan, const Pose2& prior,
                                       bool updated) const {
  ScanUpdate u;
  u.utime = scan.utime;
  u.prior = prior;
  u.pose = particles_[best()].node->pose * since_update_;
  u.matched = last_matched_;
  u.map_updated = updated;
  u.status = last_matched_ ? TrackingStatus::kOk : TrackingStatus::kDegraded;
  u.fit.quality = last_quality_;
  // The particles' spread about their weighted mean.
  const auto w = normalised_weights();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  const Pose2& b = u.pose;
  std::vector<Eigen::Vector3d> offsets;
  for (size_t i = 0; i < particles_.size(); ++i) {
    const Pose2& p = particles_[i].pose;
    offsets.emplace_back(p.x - b.x, p.y - b.y, wrap_angle(p.theta - b.theta));
    mean += w[i] * offsets.back();
  }
  u.covariance = Eigen::Matrix3d::Identity() * 1e-6;
  for (size_t i = 0; i < particles_.size(); ++i)
    u.covariance += w[i] * (offsets[i] - mean) * (offsets[i] - mean).transpose();
  return u;
}

void GmappingMapper::start(const RangeScan& scan) {
  Particle first(config_.map.resolution, config_.gmapping.occupied_share);
  first.pose = config_.initial();
  count_draws({register_scan(first.map, first.pose, scan)}, first.pose);
  first.node = std::make_shared<Node>(first.pose, 0, nullptr);
  particles_.assign(static_cast<size_t>(config_.gmapping.particles), first);
  filter_counts_.updates = 1;
}

Eigen::Vector3d GmappingMapper::motion_sigma(const Pose2& m) const {
  const auto& g = config_.gmapping;
  // GMapping's MotionModel::drawFromMotion: the sideways term is 0.3 srr.
  const double sxy = 0.3 * g.srr;
  const double dx = std::abs(m.x), dy = std::abs(m.y), dt = std::abs(wrap_angle(m.theta));
  const Eigen::Vector3d per_step(g.srr * dx + g.str * dt + sxy * dy,
                                 g.srr * dy + g.str * dt + sxy * dx,
                                 g.stt * dt + g.srt * std::hypot(m.x, m.y));
  // n pieces of 1/n of the step, each drawn: the noise's standard deviation over them is
  // that of one piece times sqrt(n), that of the whole step over sqrt(n).
  // (A step of exactly the piece's length is one piece, whatever the rounding.)
  constexpr double kRounding = 1e-9;
  const double pieces =
      std::max({1.0, std::ceil(std::hypot(m.x, m.y) / g.noise_step_linear - kRounding),
                std::ceil(dt / g.noise_step_angular - kRounding)});
  return per_step / std::sqrt(pieces);
}

Pose2 GmappingMapper::sample_motion(const Pose2& from, const Pose2& motion,
                                    const Eigen::Vector3d& sigma) {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double ex = sigma.x() * unit(rng_);
  const double ey = sigma.y() * unit(rng_);
  const double et = sigma.z() * unit(rng_);
  return from * Pose2(motion.x + ex, motion.y + ey, motion.theta + et);
}

Pose2 GmappingMapper::sample(const Proposal& proposal) {
  std::normal_distribution<double> unit(0.0, 1.0);
  Eigen::Vector3d z;
  for (int k = 0; k < 3; ++k) z[k] = unit(rng_);
  const Eigen::Matrix3d c = proposal.covariance + Eigen::Matrix3d::Identity() * 1e-12;
  const Eigen::Vector3d d = Eigen::LLT<Eigen::Matrix3d>(c).matrixL() * z;
  const Pose2& m = proposal.mean;
  return Pose2(m.x + d.x(), m.y + d.y(), wrap_angle(m.theta + d.z()));
}

void GmappingMapper::update(const RangeScan& scan, const Pose2& motion) {
  const size_t n = particles_.size();
  // The motion model's density never divides by zero: a step with no motion still allows a
  // millimetre (a milliradian) of it.
  const Eigen::Vector3d density_sigma =
      motion_variance_.cwiseSqrt().cwiseMax(Eigen::Vector3d(1e-3, 1e-3, 1e-3));
  std::vector<Pose2> from(n), predicted(n), sampled(n);
  for (size_t i = 0; i < n; ++i) {
    from[i] = particles_[i].node->pose;
    predicted[i] = from[i] * motion;
    sampled[i] = particles_[i].pose;
  }
  std::vector<Climb> climbs(n);
  std::vector<Proposal> proposals(n);
  for_each_particle([&](size_t i) {
    climbs[i] = climb_with_recovery(particles_[i].map, sampled[i], scan, config_.gmapping);
    proposals[i] =
        improved_proposal(climbs[i], from[i], predicted[i], density_sigma, config_.gmapping);
  });
  for (size_t i = 0; i < n; ++i) {
    Particle& p = particles_[i];
    double log_likelihood = climbs[i].tried.front().log_likelihood;  // at the sample
    if (climbs[i].fit.score > config_.gmapping.min_score) {
      p.pose = sample(proposals[i]);
      log_likelihood = proposals[i].log_weight;
    } else {
      p.pose = sampled[i];
      ++filter_counts_.matches_refused;
    }
    p.log_weight += log_likelihood;
    p.total_log_weight += log_likelihood;
  }
  const size_t b = best();
  const BeamFit& fit = climbs[b].fit;
  spdlog::debug(
      "update {}: best particle {} climbed {:.3f} m {:.3f} rad, {} of {} beams hit, "
      "{} poses tried",
      filter_counts_.updates, b, (climbs[b].pose.translation() - sampled[b].translation()).norm(),
      wrap_angle(climbs[b].pose.theta - sampled[b].theta), fit.hits, fit.beams,
      climbs[b].tried.size());
  last_quality_ = fit.beams > 0 ? static_cast<double>(fit.hits) / fit.beams : 0.0;
  last_matched_ = last_quality_ >= config_.match.min_quality;
  resample_if_needed();
  const long index = filter_counts_.updates++;
  std::vector<char> drawn(n);
  for_each_particle([&](size_t i) {
    Particle& p = particles_[i];
    drawn[i] = register_scan(p.map, p.pose, scan);
    p.node = std::make_shared<Node>(p.pose, index, std::move(p.node));
  });
  count_draws(drawn, particles_[best()].pose);
}

void GmappingMapper::count_draws(const std::vector<char>& drawn, const Pose2& best_pose) {
  const auto refused = std::count(drawn.begin(), drawn.end(), 0);
  if (refused == 0) return;
  // Once: a pose gone astray refuses every scan after, and the count says how many.
  if (filter_counts_.draws_refused == 0) {
    spdlog::warn(
        "gmapping: {} particles at about ({:.1f}, {:.1f}) lie beyond what their maps hold "
        "({} chunks): not drawn (later ones are counted in filter_draws_refused)",
        refused, best_pose.x, best_pose.y, PatchGrid::kMaxChunks);
  }
  filter_counts_.draws_refused += refused;
}

std::vector<double> GmappingMapper::normalised_weights() const {
  const double n = static_cast<double>(particles_.size());
  double top = -INFINITY;
  for (const auto& p : particles_) top = std::max(top, p.log_weight);
  const double gain = 1.0 / (config_.gmapping.likelihood_gain * n);
  std::vector<double> w;
  double sum = 0.0;
  for (const auto& p : particles_) sum += w.emplace_back(std::exp(gain * (p.log_weight - top)));
  for (auto& v : w) v /= sum;
  return w;
}

void GmappingMapper::resample_if_needed() {
  const auto w = normalised_weights();
  const double n = static_cast<double>(particles_.size());
  if (effective_sample_size(w) >= config_.gmapping.resample_threshold * n) return;
  const auto chosen = resample_low_variance(w, rng_);
  std::vector<Particle> next;
  next.reserve(particles_.size());
  for (size_t k : chosen) {
    next.push_back(particles_[k]);
    next.back().log_weight = 0.0;
  }
  particles_ = std::move(next);
  ++filter_counts_.resamples;
}

size_t GmappingMapper::best() const {
  size_t b = 0;
  for (size_t i = 1; i < particles_.size(); ++i) {
    if (particles_[i].total_log_weight > particles_[b].total_log_weight) b = i;
  }
  return b;
}

std::vector<const GmappingMapper::Node*> GmappingMapper::lineage(size_t particle) const {
  std::vector<const Node*> nodes;
  for (const Node* n = particles_[particle].node.get(); n != nullptr; n = n->parent.get())
    nodes.push_back(n);
  std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

std::vector<Pose2> GmappingMapper::scan_poses() const {
  std::vector<Pose2> poses;
  if (particles_.empty()) return poses;
  const auto nodes = lineage(best());
  for (const auto& s : scans_)
    poses.push_back(nodes[static_cast<size_t>(s.update)]->pose * s.offset);
  return poses;
}

void GmappingMapper::draw(ScanMap& map, const Node& node) const {
  const DrawnScan& scan = *update_scans_[static_cast<size_t>(node.update)];
  std::vector<Eigen::Vector2d> world;
  transform_points(node.pose, scan.points, world);
  map.integrate(node.pose.transform(scan.sensor), world, true);
}

ScanMap GmappingMapper::render() const {
  ScanMap map(drawn_map_config());
  if (particles_.empty()) return map;
  for (const Node* node : lineage(best())) draw(map, *node);
  return map;
}

void GmappingMapper::draw_live() {
  const size_t b = best();
  const auto nodes = lineage(b);
  const bool extends = drawn_ && static_cast<size_t>(drawn_->update) < nodes.size() &&
                       nodes[static_cast<size_t>(drawn_->update)] == drawn_.get();
  if (!extends) {
    live_map_.emplace(drawn_map_config());
    for (const Node* node : nodes) draw(*live_map_, *node);
  } else {
    for (size_t k = static_cast<size_t>(drawn_->update) + 1; k < nodes.size(); ++k)
      draw(*live_map_, *nodes[k]);
  }
  drawn_ = particles_[b].node;
}

const ScanMap& GmappingMapper::map() const {
  return live_map_ ? *live_map_ : empty_map_;
}

void GmappingMapper::save(const std::string& dir, const Pose2& odom_from_driver) const {
  const Pose2 pose = particles_.empty() ? Pose2() : particles_[best()].node->pose * since_update_;
  const Pose2 map_from_odom =
      (last_odometry_ ? pose * last_odometry_->inverse() : Pose2()) * odom_from_driver;
  if (live_map_) {
    save_map_folder(dir, *live_map_, map_from_odom);
  } else {
    save_map_folder(dir, render(), map_from_odom);
  }
}

std::vector<Pose2> GmappingMapper::particle_poses() const {
  std::vector<Pose2> poses;
  for (const auto& p : particles_) poses.push_back(p.pose);
  return poses;
}

std::vector<double> GmappingMapper::particle_weights() const {
  return particles_.empty() ? std::vector<double>{} : normalised_weights();
}

size_t GmappingMapper::memory_bytes() const {
  size_t bytes = 0;
  for (const auto& p : particles_) bytes += p.map.shared_memory_bytes() + sizeof(Particle);
  bytes += static_cast<size_t>(filter_counts_.updates) * particles_.size() * sizeof(Node);
  for (const auto& s : update_scans_) bytes += s->points.size() * sizeof(Eigen::Vector2d);
  return bytes + scans_.size() * sizeof(ScanRecord);
}

}  // namespace slamnav::mapper
