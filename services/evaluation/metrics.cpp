#include "metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slamnav::eval {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Pairs of (estimate, reference) positions at the estimate's times.
struct Matched {
  std::vector<Pose2> estimate;
  std::vector<Pose2> reference;
};

Matched match(const Trajectory& estimate, const Trajectory& reference_in) {
  const Trajectory reference = sorted_by_time(reference_in);
  Matched m;
  for (const auto& p : estimate) {
    if (const auto r = pose_at(reference, p.utime)) {
      m.estimate.push_back(p.pose);
      m.reference.push_back(*r);
    }
  }
  return m;
}

}  // namespace

Trajectory sorted_by_time(Trajectory trajectory) {
  std::stable_sort(trajectory.begin(), trajectory.end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.utime < b.utime; });
  return trajectory;
}

std::optional<Pose2> pose_at(const Trajectory& t, int64_t utime, int64_t tolerance_us) {
  if (t.empty()) return std::nullopt;
  const auto after = std::lower_bound(t.begin(), t.end(), utime,
                                      [](const StampedPose& p, int64_t u) { return p.utime < u; });
  const StampedPose* nearest = nullptr;
  if (after != t.end()) nearest = &*after;
  if (after != t.begin()) {
    const auto& before = *(after - 1);
    if (!nearest || utime - before.utime < nearest->utime - utime) nearest = &before;
  }
  if (nearest && std::llabs(nearest->utime - utime) <= tolerance_us) return nearest->pose;
  if (after == t.end() || after == t.begin()) return std::nullopt;
  const auto& a = *(after - 1);
  const auto& b = *after;
  const double f = static_cast<double>(utime - a.utime) / static_cast<double>(b.utime - a.utime);
  return interpolate(a.pose, b.pose, f);
}

MeanStd mean_std(const std::vector<double>& values) {
  MeanStd r;
  r.n = values.size();
  if (values.empty()) return r;
  double sum = 0.0;
  for (double v : values) sum += v;
  r.mean = sum / static_cast<double>(values.size());
  if (values.size() > 1) {
    double sq = 0.0;
    for (double v : values) sq += (v - r.mean) * (v - r.mean);
    r.std = std::sqrt(sq / static_cast<double>(values.size() - 1));
  }
  return r;
}

RelationsResult relations_error(const Trajectory& estimate_in,
                                const std::vector<Relation>& relations) {
  const Trajectory estimate = sorted_by_time(estimate_in);
  RelationsResult out;
  out.total = relations.size();
  std::vector<double> trans, rot, trans_sq, rot_sq;
  for (const auto& rel : relations) {
    const auto a = pose_at(estimate, rel.t1);
    const auto b = pose_at(estimate, rel.t2);
    if (!a || !b) continue;
    const Pose2 motion = between(*a, *b);
    const double ex = motion.x - rel.motion.x;
    const double ey = motion.y - rel.motion.y;
    const double et = std::abs(wrap_angle(motion.theta - rel.motion.theta)) * kRadToDeg;
    trans.push_back(std::sqrt(ex * ex + ey * ey));
    rot.push_back(et);
    trans_sq.push_back(ex * ex + ey * ey);
    rot_sq.push_back(et * et);
  }
  out.matched = trans.size();
  if (out.matched == 0) {
    throw std::invalid_argument("relations: none of the " + std::to_string(relations.size()) +
                                " relations has both its times within the trajectory (are they of "
                                "the same log and clock?)");
  }
  out.translational_m = mean_std(trans);
  out.rotational_deg = mean_std(rot);
  out.translational_sq_m2 = mean_std(trans_sq);
  out.rotational_sq_deg2 = mean_std(rot_sq);
  return out;
}

TrajectoryDifference compare_trajectories(const Trajectory& a, const Trajectory& b) {
  TrajectoryDifference d;
  for (size_t i = 0, j = 0; i < a.size() || j < b.size();) {
    if (j >= b.size() || (i < a.size() && a[i].utime < b[j].utime)) {
      ++d.unpaired, ++i;
    } else if (i >= a.size() || b[j].utime < a[i].utime) {
      ++d.unpaired, ++j;
    } else {
      d.largest = std::max({d.largest, std::abs(a[i].pose.x - b[j].pose.x),
                            std::abs(a[i].pose.y - b[j].pose.y),
                            std::abs(wrap_angle(a[i].pose.theta - b[j].pose.theta))});
      ++i, ++j;
    }
  }
  return d;
}

AteResult absolute_trajectory_error(const Trajectory& estimate, const Trajectory& reference) {
  AteResult out;
  const Matched m = match(estimate, reference);
  out.matched = m.estimate.size();
  if (m.estimate.empty()) {
    throw std::invalid_argument(
        "ate: none of the " + std::to_string(estimate.size()) +
        " poses has a reference pose at its time (are they of the same log and clock?)");
  }
  Eigen::Vector2d ce = Eigen::Vector2d::Zero(), cr = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < m.estimate.size(); ++i) {
    ce += m.estimate[i].translation();
    cr += m.reference[i].translation();
  }
  ce /= static_cast<double>(m.estimate.size());
  cr /= static_cast<double>(m.estimate.size());
  // Rotation maximising sum of (R e_i) . r_i over centred points (2D Umeyama, no scale).
  double sxx = 0.0, sxy = 0.0;
  for (size_t i = 0; i < m.estimate.size(); ++i) {
    const Eigen::Vector2d e = m.estimate[i].translation() - ce;
    const Eigen::Vector2d r = m.reference[i].translation() - cr;
    sxx += e.x() * r.x() + e.y() * r.y();
    sxy += e.x() * r.y() - e.y() * r.x();
  }
  const double angle = m.estimate.size() > 1 ? std::atan2(sxy, sxx) : 0.0;
  const Eigen::Matrix2d rot = Pose2(0, 0, angle).rotation();
  const Eigen::Vector2d t = cr - rot * ce;
  out.alignment = {t.x(), t.y(), angle};
  double sq = 0.0, sum = 0.0, rot_sum = 0.0;
  for (size_t i = 0; i < m.estimate.size(); ++i) {
    const Pose2 aligned = out.alignment * m.estimate[i];
    const double err = (aligned.translation() - m.reference[i].translation()).norm();
    sq += err * err;
    sum += err;
    out.max_m = std::max(out.max_m, err);
    rot_sum += std::abs(wrap_angle(aligned.theta - m.reference[i].theta)) * kRadToDeg;
  }
  const auto n = static_cast<double>(m.estimate.size());
  out.rmse_m = std::sqrt(sq / n);
  out.mean_m = sum / n;
  out.rotational_mean_deg = rot_sum / n;
  return out;
}

RpeResult relative_pose_error(const Trajectory& estimate, const Trajectory& reference,
                              double distance_m) {
  RpeResult out;
  out.distance_m = distance_m;
  const Matched m = match(estimate, reference);
  if (m.reference.size() < 2) return out;
  std::vector<double> along(m.reference.size(), 0.0);
  for (size_t i = 1; i < along.size(); ++i) {
    along[i] =
        along[i - 1] + (m.reference[i].translation() - m.reference[i - 1].translation()).norm();
  }
  double sq = 0.0, rot = 0.0;
  size_t j = 0;
  for (size_t i = 0; i < along.size(); ++i) {
    j = std::max(j, i + 1);
    while (j < along.size() && along[j] - along[i] < distance_m) ++j;
    if (j >= along.size()) break;
    const Pose2 error =
        between(between(m.reference[i], m.reference[j]), between(m.estimate[i], m.estimate[j]));
    sq += error.x * error.x + error.y * error.y;
    rot += std::abs(error.theta) * kRadToDeg;
    ++out.pairs;
  }
  if (out.pairs > 0) {
    out.translational_rmse_m = std::sqrt(sq / static_cast<double>(out.pairs));
    out.rotational_mean_deg = rot / static_cast<double>(out.pairs);
  }
  return out;
}

std::vector<Relation> make_relations(const Trajectory& reference, const RelationsOptions& options) {
  std::vector<Relation> out;
  const size_t n = reference.size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n && j <= i + static_cast<size_t>(options.window); ++j) {
      out.push_back(
          {reference[i].utime, reference[j].utime, between(reference[i].pose, reference[j].pose)});
    }
  }
  if (n >= 2) {
    std::mt19937 rng(options.seed);
    std::uniform_int_distribution<size_t> pick(0, n - 1);
    for (int k = 0; k < options.random_pairs; ++k) {
      size_t i = pick(rng), j = pick(rng);
      if (i == j) continue;
      if (i > j) std::swap(i, j);
      out.push_back(
          {reference[i].utime, reference[j].utime, between(reference[i].pose, reference[j].pose)});
    }
  }
  return out;
}

}  // namespace slamnav::eval
