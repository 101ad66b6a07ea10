#pragma once
// Settings of the GMapping filter (--method gmapping, docs/mapper.md "GMapping"). Defaults are
// those of the ROS gmapping node; where GMapping gives a variance-like constant, the field here
// is the standard deviation in SI units that gives the same formula (named beside it).
#include "slamnav/common/config.hpp"

namespace slamnav::mapper {

struct GmappingConfig {
  int particles = 30;
  int seed = 1;  // the filter's random draws: a run is the same for the same seed
  // Odometry motion model, as GMapping's code applies them (standard deviations of the noise
  // added to each odometry step): srr m per m driven and str m per rad turned, on the
  // translation; stt rad per rad turned and srt rad per m driven, on the rotation.
  double srr = 0.1;
  double srt = 0.2;
  double str = 0.1;
  double stt = 0.2;
  // GMapping draws the noise once per scan, so the same path gets less noise the more often
  // scans come (it adds up as a random walk). Here a step longer than these is drawn as that
  // many pieces of them: the noise is GMapping's at a scan every 5 cm or 0.05 rad, whatever the
  // scan rate (the robot's own 10 Hz scans are shorter steps: GMapping's noise exactly).
  double noise_step_linear = 0.05;   // m
  double noise_step_angular = 0.05;  // rad
  // The filter updates (matches, weighs, resamples, draws the scan) once the robot has driven
  // this far or turned this much since the last update; scans in between are placed by odometry.
  double linear_update = 1.0;   // m
  double angular_update = 0.5;  // rad
  // Resample when N_eff falls below this share of the particles.
  double resample_threshold = 0.5;
  // m, GMapping's maxUrange: longer beams are matched not at all and draw free space up to here.
  double update_range = 20.0;
  // The likelihood field: a beam end looks for a map point in the cells this many cells around
  // its own, in a cell whose share of hits exceeds occupied_share with a free cell before it.
  int kernel_size = 1;
  double occupied_share = 0.1;
  // Hill-climb score per beam exp(-d^2 / (2 s^2)) (GMapping's sigma 0.05 m^2 is s = 0.158 m)
  // and observation log-likelihood -d^2 / (2 l^2) (lsigma 0.075 is l = 0.194 m); a beam with no
  // map point near its end adds miss_log_likelihood (GMapping's -0.5 / lsigma).
  double score_sigma = 0.158;
  double likelihood_sigma = 0.194;
  double miss_log_likelihood = -6.67;
  // Weights are exp(log-likelihood / (gain * particles)) (GMapping's ogain): smoothed so
  // one update does not decide the filter.
  double likelihood_gain = 3.0;
  // The hill climb: first steps (m, rad), halved this many times when no step improves.
  double linear_step = 0.05;
  double angular_step = 0.05;
  int refinements = 5;
  int match_beam_step = 1;  // every n-th usable beam is scored
  // A match scoring no more than this (sum of beam scores) leaves the particle at its sample.
  double min_score = 0.0;
  // The improved proposal (Grisetti 2007, eqs. 18-20) is the Gaussian of the hill climb's
  // poses within this of its best, weighed by observation and motion likelihood.
  double proposal_window_xy = 0.1;     // m
  double proposal_window_theta = 0.1;  // rad
  int threads = 0;                     // particles matched in parallel; 0 = every core
  // Beyond GMapping, off by default: a particle whose climb ends with fewer than recovery_share
  // of its beams on the map (odometry that turned further than its draws reach) searches a grid
  // of starts this wide around its draw, every recovery_beam_step-th beam, and climbs again from
  // the best. It mends exp2's map (odometry off by up to 0.26 rad per half metre) but made aces
  // and edmonton worse (docs/mapper.md).
  bool recovery = false;
  double recovery_share = 0.5;
  double recovery_window_xy = 0.3;     // m, half-width
  double recovery_window_theta = 0.3;  // rad, half-width
  double recovery_step_xy = 0.1;       // m
  double recovery_step_theta = 0.05;   // rad
  int recovery_beam_step = 4;
  // The published and saved map draws the best particle's update scans, one a metre rather
  // than ten a second: a cell is an obstacle after this many of them hit it (map.obstacle_hits
  // for the other methods).
  int obstacle_hits = 1;
  template <class V>
  void visit(V& v) {
    v("particles", particles, config::in_range(1, 10000));
    v("seed", seed, config::in_range(0, 1 << 30));
    v("srr", srr, config::in_range(0.0, 10.0));
    v("srt", srt, config::in_range(0.0, 10.0));
    v("str", str, config::in_range(0.0, 10.0));
    v("stt", stt, config::in_range(0.0, 10.0));
    v("noise_step_linear", noise_step_linear, config::in_range(1e-4, 100.0));
    v("noise_step_angular", noise_step_angular, config::in_range(1e-4, 10.0));
    v("linear_update", linear_update, config::in_range(0.0, 1000.0));
    v("angular_update", angular_update, config::in_range(0.0, 100.0));
    v("resample_threshold", resample_threshold, config::in_range(0.0, 1.0));
    v("update_range", update_range, config::in_range(0.1, 1000.0));
    v("kernel_size", kernel_size, config::in_range(0, 10));
    v("occupied_share", occupied_share, config::in_range(0.0, 1.0));
    v("score_sigma", score_sigma, config::in_range(1e-4, 10.0));
    v("likelihood_sigma", likelihood_sigma, config::in_range(1e-4, 10.0));
    v("miss_log_likelihood", miss_log_likelihood, config::in_range(-1e6, 0.0));
    v("likelihood_gain", likelihood_gain, config::in_range(1e-3, 1e6));
    v("linear_step", linear_step, config::in_range(1e-4, 10.0));
    v("angular_step", angular_step, config::in_range(1e-4, 3.2));
    v("refinements", refinements, config::in_range(0, 30));
    v("match_beam_step", match_beam_step, config::in_range(1, 1000));
    v("min_score", min_score, config::in_range(0.0, 1e9));
    v("proposal_window_xy", proposal_window_xy, config::in_range(0.0, 10.0));
    v("proposal_window_theta", proposal_window_theta, config::in_range(0.0, 3.2));
    v("threads", threads, config::in_range(0, 256));
    v("recovery", recovery);
    v("recovery_share", recovery_share, config::in_range(0.0, 1.0));
    v("recovery_window_xy", recovery_window_xy, config::in_range(0.0, 10.0));
    v("recovery_window_theta", recovery_window_theta, config::in_range(0.0, 3.2));
    v("recovery_step_xy", recovery_step_xy, config::in_range(0.001, 10.0));
    v("recovery_step_theta", recovery_step_theta, config::in_range(0.001, 3.2));
    v("recovery_beam_step", recovery_beam_step, config::in_range(1, 1000));
    v("obstacle_hits", obstacle_hits, config::in_range(1, 60000));
  }
};

}  // namespace slamnav::mapper
