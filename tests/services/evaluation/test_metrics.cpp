#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "evaluation/metrics.hpp"
#include "evaluation/odometry_noise.hpp"

using namespace slamnav::eval;
using slamnav::Pose2;

namespace {
// A wandering reference path, one pose per 0.5 s.
Trajectory path(int n = 200) {
  Trajectory t;
  Pose2 p;
  for (int i = 0; i < n; ++i) {
    t.push_back({1'000'000 + i * 500'000LL, p});
    p = p * Pose2(0.2, 0.0, 0.15 * std::sin(i * 0.1));
  }
  return t;
}
}  // namespace

TEST(Metrics, PoseAtTakesTheNearestOrInterpolates) {
  const Trajectory t = {{0, {0, 0, 0}}, {1'000'000, {1, 0, 0.2}}};
  EXPECT_DOUBLE_EQ(pose_at(t, 50'000)->x, 0.0) << "nearest within 0.1 s";
  EXPECT_NEAR(pose_at(t, 500'000)->x, 0.5, 1e-12);
  EXPECT_NEAR(pose_at(t, 500'000)->theta, 0.1, 1e-12);
  EXPECT_FALSE(pose_at(t, 1'200'000)) << "past the end";
}

TEST(Metrics, RelationsErrorIsZeroOnTheReference) {
  const auto ref = path();
  const auto rels = make_relations(ref, {});
  const auto r = relations_error(ref, rels);
  EXPECT_EQ(r.matched, rels.size());
  EXPECT_NEAR(r.translational_m.mean, 0.0, 1e-12);
  EXPECT_NEAR(r.rotational_deg.mean, 0.0, 1e-9);
}

TEST(Metrics, RelationsErrorOfAKnownPerturbation) {
  // Each relation's motion off by (0.03, 0.04, 1 deg): translational 0.05 m, rotational 1 deg.
  const auto ref = path();
  std::vector<Relation> rels;
  for (size_t i = 0; i + 3 < ref.size(); i += 3) {
    Pose2 m = slamnav::between(ref[i].pose, ref[i + 3].pose);
    m.x += 0.03;
    m.y -= 0.04;
    m.theta += M_PI / 180;
    rels.push_back({ref[i].utime, ref[i + 3].utime, m});
  }
  rels.push_back({0, 1, {}});  // before the trajectory: not matched
  const auto r = relations_error(ref, rels);
  EXPECT_EQ(r.matched, rels.size() - 1);
  EXPECT_EQ(r.total, rels.size());
  EXPECT_NEAR(r.translational_m.mean, 0.05, 1e-9);
  EXPECT_NEAR(r.translational_m.std, 0.0, 1e-9);
  EXPECT_NEAR(r.rotational_deg.mean, 1.0, 1e-9);
  EXPECT_NEAR(r.translational_sq_m2.mean, 0.0025, 1e-12);
}

TEST(Metrics, NothingMatchedIsAnErrorNotAZero) {
  const auto ref = path();
  Trajectory elsewhere = ref;
  for (auto& p : elsewhere) p.utime += 3'600'000'000LL;  // an hour later: no time in common
  EXPECT_THROW(relations_error(elsewhere, make_relations(ref, {})), std::invalid_argument);
  EXPECT_THROW(absolute_trajectory_error(elsewhere, ref), std::invalid_argument);
  EXPECT_THROW(relations_error(ref, {}), std::invalid_argument);
}

TEST(Metrics, CompareTrajectoriesPairsByTimeAndReportsTheLargestDifference) {
  const Trajectory a = {{0, {0, 0, 0}}, {100, {1, 0, 3.1}}, {200, {2, 0, 0}}};
  Trajectory b = {{0, {0, 0, 0}}, {100, {1, 0.25, -3.1}}, {300, {3, 0, 0}}};
  const auto d = compare_trajectories(a, b);
  EXPECT_EQ(d.unpaired, 2u) << "200 and 300 have no partner";
  EXPECT_NEAR(d.largest, 0.25, 1e-12) << "theta 3.1 against -3.1 is 0.08 rad apart, wrapped";
  EXPECT_EQ(compare_trajectories(a, a).largest, 0.0);
}

TEST(Metrics, AteAlignsARigidlyMovedCopyToZero) {
  const auto ref = path();
  Trajectory moved = ref;
  const Pose2 offset(3.0, -2.0, 0.7);
  for (auto& p : moved) p.pose = offset * p.pose;
  const auto a = absolute_trajectory_error(moved, ref);
  EXPECT_EQ(a.matched, ref.size());
  EXPECT_NEAR(a.rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(a.rotational_mean_deg, 0.0, 1e-7);
  const Pose2 back = a.alignment * offset;
  EXPECT_NEAR(back.x, 0.0, 1e-9);
  EXPECT_NEAR(back.theta, 0.0, 1e-9);
}

TEST(Metrics, AteOfAKnownOffsetShape) {
  // Half the poses shifted +d, half -d, perpendicular to a straight line: no rigid motion
  // removes it, RMSE is d.
  Trajectory ref, est;
  for (int i = 0; i < 100; ++i) {
    ref.push_back({i * 100'000LL, {i * 0.1, 0.0, 0.0}});
    est.push_back({i * 100'000LL, {i * 0.1, i % 2 ? 0.05 : -0.05, 0.0}});
  }
  // The best rigid alignment can only do a hair better than leaving it: the offsets barely
  // correlate with position.
  const double rmse = absolute_trajectory_error(est, ref).rmse_m;
  EXPECT_LE(rmse, 0.05 + 1e-12);
  EXPECT_GT(rmse, 0.0499);
}

TEST(Metrics, RpeSeesAScaleErrorPerDistance) {
  // Straight, so the displacement over 5 m of path is 5 m and a 10 % scale error is 0.5 m.
  Trajectory ref;
  for (int i = 0; i < 200; ++i) ref.push_back({i * 500'000LL, {0.2 * i, 0.0, 0.0}});
  Trajectory est = ref;
  for (size_t i = 1; i < est.size(); ++i) {
    Pose2 step = slamnav::between(ref[i - 1].pose, ref[i].pose);
    step.x *= 1.1;  // 10 % too long
    est[i].pose = est[i - 1].pose * step;
  }
  const auto r = relative_pose_error(est, ref, 5.0);
  EXPECT_GT(r.pairs, 100u);
  // Which pose first reaches 5.0 m depends on the rounding of the summed path (25 or 26 steps).
  EXPECT_NEAR(r.translational_rmse_m, 0.5, 0.01);
}

TEST(Metrics, MakeRelationsIsSeededAndWindowed) {
  const auto ref = path(50);
  RelationsOptions o;
  o.window = 2;
  o.random_pairs = 10;
  const auto a = make_relations(ref, o);
  const auto b = make_relations(ref, o);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.back().t1, b.back().t1);
  EXPECT_GE(a.size(), 49u + 48u);
  o.seed = 2;
  const auto c = make_relations(ref, o);
  EXPECT_NE(c.back().t1 * 7 + c.back().t2, a.back().t1 * 7 + a.back().t2);
}

namespace {
// Odometry then a scan every 0.1 s, driving `step` each time.
Dataset drive(int n, const Pose2& step) {
  Dataset d;
  Pose2 p;
  for (int i = 0; i < n; ++i) {
    Event o;
    o.kind = Event::Kind::kOdometry;
    o.utime = i * 100'000LL;
    o.odometry.pose = p;
    d.events.push_back(o);
    Event s;
    s.kind = Event::Kind::kScan;
    s.utime = o.utime + 1;
    d.events.push_back(s);
    p = p * step;
  }
  return d;
}
std::vector<Pose2> odometry_of(const Dataset& d) {
  std::vector<Pose2> out;
  for (const auto& e : d.events)
    if (e.kind == Event::Kind::kOdometry) out.push_back(e.odometry.pose);
  return out;
}
OdometryNoise realistic_only(double wheel_error, double base_error, double stalls) {
  OdometryNoise n;
  n.enabled = true;
  n.profile = "realistic";
  n.trans_per_m = n.trans_per_rad = n.rot_per_rad = n.rot_per_m = 0.0;
  n.slips_per_m = 0.0;
  n.wheel_radius_error = wheel_error;
  n.wheelbase_error = base_error;
  n.stalls_per_scan = stalls;
  return n;
}
}  // namespace

TEST(OdometryNoise, RealisticWithNoErrorsIsTheTrueMotion) {
  const Dataset d = drive(300, Pose2(0.05, 0.0, 0.03));
  Dataset a = d;
  add_odometry_noise(a, realistic_only(0.0, 0.0, 0.0));
  const auto truth = odometry_of(d), got = odometry_of(a);
  for (size_t i = 0; i < truth.size(); ++i) {
    EXPECT_NEAR(got[i].x, truth[i].x, 1e-9) << i;
    EXPECT_NEAR(got[i].theta, truth[i].theta, 1e-9) << i;
  }
}

TEST(OdometryNoise, UnequalWheelsCurveAStraightDriveSteadily) {
  const Dataset d = drive(401, Pose2(0.05, 0.0, 0.0));  // 20 m straight
  Dataset a = d;
  add_odometry_noise(a, realistic_only(0.01, 0.0, 0.0));
  const auto got = odometry_of(a);
  const double at_10m = got[200].theta, at_20m = got[400].theta;
  EXPECT_GT(std::abs(at_20m), 1e-3) << "a radius difference bends the path";
  EXPECT_NEAR(at_20m, 2.0 * at_10m, 1e-9) << "by the same angle every metre: a bias";
}

TEST(OdometryNoise, AWheelbaseErrorScalesEveryTurn) {
  const Dataset d = drive(200, Pose2(0.0, 0.0, 0.05));  // turning on the spot, 10 rad
  Dataset a = d;
  add_odometry_noise(a, realistic_only(0.0, 0.05, 0.0));
  const auto got = odometry_of(a);
  const double ratio = between(got[0], got[1]).theta / 0.05;
  EXPECT_GT(std::abs(ratio - 1.0), 1e-3);
  for (size_t i = 2; i < got.size(); ++i)
    EXPECT_NEAR(between(got[i - 1], got[i]).theta / 0.05, ratio, 1e-9) << i;
}

TEST(OdometryNoise, StallsHoldTheOdometryThenCatchUpWithTheWholeMotion) {
  const Dataset d = drive(2000, Pose2(0.02, 0.0, 0.01));
  Dataset a = d;
  add_odometry_noise(a, realistic_only(0.0, 0.0, 0.05));
  const auto truth = odometry_of(d), got = odometry_of(a);
  int stalls = 0, longest = 0, run = 0;
  for (size_t i = 1; i < got.size(); ++i) {
    const bool held = got[i].x == got[i - 1].x && got[i].theta == got[i - 1].theta;
    if (held) {
      ++run;
      continue;
    }
    if (run > 0) {
      ++stalls;
      EXPECT_NEAR(got[i].theta, truth[i].theta, 1e-9) << "the catch-up step holds the whole turn";
    }
    longest = std::max(longest, run);
    run = 0;
  }
  EXPECT_GT(stalls, 20);
  EXPECT_GE(longest, 2);
  EXPECT_LE(longest, 5);
}

TEST(OdometryNoise, TheMildProfileIgnoresTheRealisticSettings) {
  const Dataset d = drive(300, Pose2(0.05, 0.0, 0.03));
  OdometryNoise mild;
  mild.enabled = true;
  OdometryNoise changed = mild;
  changed.wheelbase_error = 0.3;
  changed.stalls_per_scan = 0.5;
  Dataset a = d, b = d;
  add_odometry_noise(a, mild);
  add_odometry_noise(b, changed);
  EXPECT_DOUBLE_EQ(odometry_of(a).back().x, odometry_of(b).back().x);
  changed.profile = "realistic";
  Dataset c = d;
  add_odometry_noise(c, changed);
  EXPECT_NE(odometry_of(a).back().x, odometry_of(c).back().x);
}

TEST(OdometryNoise, SeededDriftThatGrowsWithDistance) {
  Dataset d;
  Pose2 p;
  for (int i = 0; i < 500; ++i) {
    Event e;
    e.kind = Event::Kind::kOdometry;
    e.utime = i * 100'000LL;
    e.odometry.pose = p;
    d.events.push_back(e);
    p = p * Pose2(0.1, 0.0, 0.02);
  }
  Dataset a = d, b = d;
  OdometryNoise noise;
  noise.enabled = true;
  add_odometry_noise(a, noise);
  add_odometry_noise(b, noise);
  EXPECT_DOUBLE_EQ(a.events.back().odometry.pose.x, b.events.back().odometry.pose.x);
  auto error_at = [&](size_t i) {
    return (a.events[i].odometry.pose.translation() - d.events[i].odometry.pose.translation())
        .norm();
  };
  EXPECT_DOUBLE_EQ(error_at(0), 0.0);
  EXPECT_GT(error_at(499), error_at(20));
  noise.enabled = false;
  Dataset c = d;
  add_odometry_noise(c, noise);
  EXPECT_DOUBLE_EQ(c.events.back().odometry.pose.x, d.events.back().odometry.pose.x);
}
