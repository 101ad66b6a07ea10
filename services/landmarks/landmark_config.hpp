#pragma once
// Settings of the landmark SLAM service (thesis 3.3-3.6); docs/landmarks.md explains each.
#include <string>

#include "slamnav/common/config.hpp"

namespace slamnav::landmarks {

// Line segments (thesis Algorithm 1) and corners between consecutive ones (Algorithm 2).
struct ExtractionConfig {
  int min_points = 6;              // measurements a segment needs
  double min_length = 0.3;         // m, real length a segment needs
  double epsilon = 0.03;           // m, every point of a segment lies this close to its line
  double max_gap = 0.3;            // m, consecutive points farther apart end a segment
  double corner_min_angle = 60.0;  // degrees between the two segments
  double corner_max_angle = 120.0;
  double corner_max_distance = 0.15;  // m, the segments' nearest ends must be this close
  double range_sigma = 0.02;          // m, observation noise (range)
  double bearing_sigma = 0.01;        // rad
  bool spikes = false;                // also spike landmarks (off: legs look the same, thesis 3.3)
  double spike_min_jump = 0.5;        // m, a spike stands this much in front of both neighbours
  template <class V>
  void visit(V& v) {
    v("min_points", min_points, config::in_range(2, 10000));
    v("min_length", min_length, config::in_range(0.0, 100.0));
    v("epsilon", epsilon, config::in_range(0.001, 1.0));
    v("max_gap", max_gap, config::in_range(0.01, 10.0));
    v("corner_min_angle", corner_min_angle, config::in_range(0.0, 180.0));
    v("corner_max_angle", corner_max_angle, config::in_range(0.0, 180.0));
    v("corner_max_distance", corner_max_distance, config::in_range(0.0, 10.0));
    v("range_sigma", range_sigma, config::in_range(1e-4, 10.0));
    v("bearing_sigma", bearing_sigma, config::in_range(1e-5, 3.0));
    v("spikes", spikes);
    v("spike_min_jump", spike_min_jump, config::in_range(0.01, 100.0));
  }
};

// Odometry noise as the thesis models it (3.1.1): each wheel's distance gets zero-mean
// Gaussian noise with sigma = base + k * distance.
struct MotionNoise {
  double wheelbase = 0.52;    // m, to split an odometry increment into wheel distances
  double sigma_base = 0.001;  // m per increment
  double sigma_per_m = 0.02;  // m per m travelled
  template <class V>
  void visit(V& v) {
    v("wheelbase", wheelbase, config::in_range(0.05, 5.0));
    v("sigma_base", sigma_base, config::in_range(0.0, 1.0));
    v("sigma_per_m", sigma_per_m, config::in_range(0.0, 1.0));
  }
};

struct FilterConfig {
  std::string method = "fastslam2";  // fastslam1, fastslam2, simpleslam
  int particles = 30;                // 10-50 in the thesis
  std::string association = "ml";    // "ml": maximum likelihood; "known": the observations' ids
  double new_landmark_likelihood =
      1e-3;                         // below this best likelihood an observation is a new landmark
  std::string resampling = "neff";  // "multinomial" (thesis Algorithm 3), "low-variance", "neff"
  double neff_threshold = 0.5;      // share of particles: resample when N_eff falls below
  double simple_association = 0.2;  // m, SimpleSLAM: an observation this close is the landmark
  int seed = 1;
  MotionNoise motion;
  template <class V>
  void visit(V& v) {
    v("method", method, config::one_of({"fastslam1", "fastslam2", "simpleslam"}));
    v("particles", particles, config::in_range(1, 10000));
    v("association", association, config::one_of({"ml", "known"}));
    v("new_landmark_likelihood", new_landmark_likelihood, config::in_range(1e-300, 1.0));
    v("resampling", resampling, config::one_of({"multinomial", "low-variance", "neff"}));
    v("neff_threshold", neff_threshold, config::in_range(0.0, 1.0));
    v("simple_association", simple_association, config::in_range(0.001, 10.0));
    v("seed", seed, config::non_negative<int>());
    v.section("motion", motion);
  }
};

struct LandmarkSlamConfig {
  ExtractionConfig extraction;
  FilterConfig filter;
  template <class V>
  void visit(V& v) {
    v.section("extraction", extraction);
    v.section("filter", filter);
  }
};

}  // namespace slamnav::landmarks
