#pragma once
// Accuracy metrics against a reference.
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "dataset.hpp"
#include "trajectory_io.hpp"

namespace slamnav::eval {

// A copy sorted by time (stable): lookups need it, and a few logs step back in time.
Trajectory sorted_by_time(Trajectory trajectory);

// The pose of a time-sorted trajectory at `utime`: the nearest pose when one is within
// `tolerance_us`, else interpolated between the poses around it; nullopt outside the span.
std::optional<Pose2> pose_at(const Trajectory& trajectory, int64_t utime,
                             int64_t tolerance_us = 100000);

struct MeanStd {
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n - 1)
  size_t n = 0;
};
MeanStd mean_std(const std::vector<double>& values);

// Kuemmerle et al. 2009: per relation, the estimated motion inv(T1) T2 minus the relation,
// component-wise (angle wrapped); translational error sqrt(dx^2 + dy^2), rotational |dtheta|.
struct RelationsResult {
  size_t matched = 0;
  size_t total = 0;
  MeanStd translational_m;  // absolute
  MeanStd rotational_deg;
  MeanStd translational_sq_m2;  // squared
  MeanStd rotational_sq_deg2;
};
// Throws std::invalid_argument when no relation matches (a score over nothing is no score).
RelationsResult relations_error(const Trajectory& estimate, const std::vector<Relation>& relations);

// Absolute trajectory error after the SE(2) alignment that minimises the squared position
// error (closed form), over the estimated poses that have a reference pose at their time.
struct AteResult {
  size_t matched = 0;
  double rmse_m = 0.0;
  double mean_m = 0.0;
  double max_m = 0.0;
  double rotational_mean_deg = 0.0;
  Pose2 alignment;  // applied to the estimate
};
// Throws std::invalid_argument when no pose matches.
AteResult absolute_trajectory_error(const Trajectory& estimate, const Trajectory& reference);

// Relative pose error over reference path lengths of `distance_m`.
struct RpeResult {
  double distance_m = 0.0;
  size_t pairs = 0;
  double translational_rmse_m = 0.0;
  double rotational_mean_deg = 0.0;
};
// `pairs` is 0 when the reference is shorter than `distance_m`: the caller says so.
RpeResult relative_pose_error(const Trajectory& estimate, const Trajectory& reference,
                              double distance_m);

// Two runs of the same method on the same log (a replay against the offline run): poses are
// paired by equal time; `unpaired` counts those without a partner, `largest` is the largest
// difference of x, y (m) or wrapped theta (rad) over the pairs.
struct TrajectoryDifference {
  size_t unpaired = 0;
  double largest = 0.0;
};
TrajectoryDifference compare_trajectories(const Trajectory& a, const Trajectory& b);

// Relations from a reference trajectory: every pair up to `window` poses apart, plus
// `random_pairs` pairs drawn uniformly (seeded), for logs with a reference but no relations.
struct RelationsOptions {
  int window = 5;
  int random_pairs = 1000;
  uint32_t seed = 1;
};
std::vector<Relation> make_relations(const Trajectory& reference, const RelationsOptions& options);

}  // namespace slamnav::eval
