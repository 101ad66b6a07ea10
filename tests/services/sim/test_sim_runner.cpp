// The simulator's run without LCM: what a scripted scenario sends and when, how the runner
// follows the stack's commands, the pace against the wall clock, and sim.json.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "evaluation/trajectory_io.hpp"
#include "sim/sim_runner.hpp"

using namespace slamnav;
using namespace slamnav::sim;

namespace {

struct Recorded : SimSink {
  std::vector<WheelOdometry> odometry;
  std::vector<int64_t> scans;
  std::vector<int64_t> imu_utimes;
  std::vector<int64_t> depth_utimes;
  std::vector<std::pair<int64_t, double>> clocks;
  std::vector<TruthSample> truths;
  std::vector<int> collisions;
  int commands = 0;
  void wheel_odometry(const WheelOdometry& s) override { odometry.push_back(s); }
  void scan(const LaserScan& s) override { scans.push_back(s.utime); }
  void imu(const ImuReading& r) override { imu_utimes.push_back(r.utime); }
  void depth(const DepthImage& f) override { depth_utimes.push_back(f.utime); }
  void clock(int64_t utime, double speed) override { clocks.emplace_back(utime, speed); }
  void truth(const TruthSample& s, int c) override {
    truths.push_back(s);
    collisions.push_back(c);
  }
  void command(int64_t, double, double) override { ++commands; }
};

World open_space() {
  World w;
  w.name = "open";
  w.box(-10, -10, 10, 10);  // within the LIDAR's range everywhere
  return w;
}

// A quiet robot at the origin driving a scripted 1 m circle for `seconds`.
SimConfig circle_script(double seconds) {
  SimConfig c;
  c.start = {0, 0, 0};
  c.robot.encoder_noise = 0.0;
  c.commands = {seconds, 0.2, 0.2};
  return c;
}

RunnerOptions unpaced(double duration) {
  RunnerOptions o;
  o.speed = 0.0;
  o.duration = duration;
  // The base integrates with the robot's true geometry here, so odometry equals the truth.
  o.base.wheelbase = RobotConfig{}.wheelbase;
  o.base.left_circumference = RobotConfig{}.left_circumference;
  o.base.right_circumference = RobotConfig{}.right_circumference;
  return o;
}

void run_to_end(SimRunner& runner) {
  int64_t wall = 0;
  while (runner.advance(wall)) wall += 1000;
}

// The intervals after the second time (the first interval is up to one period short).
std::vector<int64_t> steps_of(const std::vector<int64_t>& times) {
  std::vector<int64_t> d;
  for (size_t i = 2; i < times.size(); ++i) d.push_back(times[i] - times[i - 1]);
  return d;
}

}  // namespace

TEST(SimRunner, AScriptedRunSendsOdometryScansClockAndTruthAtTheirRatesOnTheStacksClock) {
  Simulation simulation(open_space(), circle_script(10.0));
  Recorded sink;
  SimRunner runner(simulation, unpaced(10.0), sink);
  EXPECT_FALSE(runner.follows_commands());
  run_to_end(runner);
  EXPECT_EQ(simulation.utime(), 10'000'000);
  ASSERT_FALSE(sink.clocks.empty());
  ASSERT_FALSE(sink.scans.empty());
  ASSERT_FALSE(sink.odometry.empty());
  // The first tick and truth come with the first physics step, then at their periods.
  const int64_t first_step = static_cast<int64_t>(1e6 / simulation.config().physics_rate);
  EXPECT_EQ(sink.clocks.front().first, kEpochUs + first_step);
  EXPECT_EQ(sink.truths.front().utime, kEpochUs + first_step);
  for (const auto& [utime, speed] : sink.clocks) EXPECT_EQ(speed, 0.0);  // unpaced
  std::vector<int64_t> clock_times, truth_times;
  for (const auto& c : sink.clocks) clock_times.push_back(c.first);
  for (const auto& t : sink.truths) truth_times.push_back(t.utime);
  for (const int64_t d : steps_of(clock_times)) EXPECT_EQ(d, kClockPeriodUs);
  for (const int64_t d : steps_of(truth_times)) EXPECT_EQ(d, kTruthPeriodUs);
  EXPECT_NEAR(static_cast<double>(sink.scans.size()), 10.0 * 10.0, 2.0);
  EXPECT_NEAR(static_cast<double>(sink.odometry.size()), 10.0 * 50.0, 5.0);
  EXPECT_GE(sink.scans.front(), kEpochUs);
  EXPECT_EQ(sink.commands, 0);  // direct mode drives the motors itself
  // Noise-free encoders and the true geometry: the odometry follows the true circle.
  const TruthSample& last_truth = sink.truths.back();
  const WheelOdometry& last = sink.odometry.back();
  EXPECT_NEAR(last.pose.x, last_truth.pose.x, 0.02);
  EXPECT_NEAR(last.pose.y, last_truth.pose.y, 0.02);
  EXPECT_NEAR(std::abs(last_truth.pose.theta), std::abs(std::remainder(0.2 * 10.0, 2 * M_PI)), 0.1);
  EXPECT_EQ(sink.collisions.back(), 0);
}

TEST(SimRunner, AnImuIsReadAtItsRateOnTheStacksClock) {
  SimConfig config = circle_script(2.0);
  Recorded without;
  Simulation plain(open_space(), config);
  SimRunner plain_runner(plain, unpaced(2.0), without);
  run_to_end(plain_runner);
  EXPECT_TRUE(without.imu_utimes.empty());
  config.imu.enabled = true;
  Simulation simulation(open_space(), config);
  Recorded sink;
  SimRunner runner(simulation, unpaced(2.0), sink);
  run_to_end(runner);
  ASSERT_EQ(sink.imu_utimes.size(), 200u);
  EXPECT_GE(sink.imu_utimes.front(), kEpochUs);
  for (const int64_t d : steps_of(sink.imu_utimes)) EXPECT_EQ(d, 10'000);
}

TEST(SimRunner, ADepthCameraIsReadAtItsRateOnTheStacksClock) {
  SimConfig config = circle_script(2.0);
  Recorded without;
  Simulation plain(open_space(), config);
  SimRunner plain_runner(plain, unpaced(2.0), without);
  run_to_end(plain_runner);
  EXPECT_TRUE(without.depth_utimes.empty());
  config.depth_camera.enabled = true;
  config.depth_camera.width = 16;  // a small frame: only the times are looked at
  config.depth_camera.height = 12;
  Simulation simulation(open_space(), config);
  Recorded sink;
  SimRunner runner(simulation, unpaced(2.0), sink);
  run_to_end(runner);
  ASSERT_EQ(sink.depth_utimes.size(), 20u);
  EXPECT_GE(sink.depth_utimes.front(), kEpochUs);
  for (const int64_t d : steps_of(sink.depth_utimes)) EXPECT_EQ(d, 100'000);
}

TEST(SimRunner, WithoutAScriptTheMotorsFollowTheStacksCommands) {
  SimConfig config = circle_script(0.0);
  config.commands.clear();
  Simulation simulation(open_space(), config);
  Recorded sink;
  SimRunner runner(simulation, unpaced(4.0), sink);
  ASSERT_TRUE(runner.follows_commands());
  runner.on_velocity_command(0.2, 0.0);
  run_to_end(runner);
  // 4 s at 0.2 m/s, less the ramp up at max_accel 0.5 m/s^2 (0.04 m).
  EXPECT_NEAR(sink.truths.back().pose.x, 0.8 - 0.04, 0.02);
  EXPECT_NEAR(sink.truths.back().pose.y, 0.0, 1e-6);
}

TEST(SimRunner, AScriptedRunIgnoresTheStacksCommands) {
  Simulation simulation(open_space(), circle_script(3.0));
  Recorded sink;
  SimRunner runner(simulation, unpaced(3.0), sink);
  runner.on_velocity_command(0.0, 0.0);
  run_to_end(runner);
  EXPECT_GT(std::hypot(sink.truths.back().pose.x, sink.truths.back().pose.y), 0.4);
}

TEST(SimRunner, PacedSimulatedTimeFollowsTheWallClockTimesTheSpeed) {
  Simulation simulation(open_space(), circle_script(5.0));
  Recorded sink;
  RunnerOptions options = unpaced(0.0);
  options.speed = 4.0;
  SimRunner runner(simulation, options, sink);
  for (int64_t wall = 0; wall <= 1'000'000; wall += 10'000) ASSERT_TRUE(runner.advance(wall));
  EXPECT_NEAR(static_cast<double>(simulation.utime()), 4e6, 50'000.0);
  EXPECT_NEAR(runner.real_time_factor(), 4.0, 0.1);
  EXPECT_DOUBLE_EQ(sink.clocks.back().second, 4.0);
}

// The service calls advance() about every millisecond, more often than one physics step
// (5 ms) of simulated time: the steps must not run ahead of the pace.
TEST(SimRunner, CallsMoreOftenThanAPhysicsStepKeepThePace) {
  for (const double speed : {1.0, 2.5, 10.0}) {
    Simulation simulation(open_space(), circle_script(20.0));
    Recorded sink;
    RunnerOptions options = unpaced(0.0);
    options.speed = speed;
    SimRunner runner(simulation, options, sink);
    for (int64_t wall = 0; wall <= 1'000'000; wall += 1'300) ASSERT_TRUE(runner.advance(wall));
    EXPECT_NEAR(static_cast<double>(simulation.utime()), speed * 1e6, 10'000.0) << speed << "x";
  }
}

TEST(SimRunner, InLockstepTimeStandsStillAheadOfTheStackAndTheClockSaysSo) {
  Simulation simulation(open_space(), circle_script(5.0));
  Recorded sink;
  RunnerOptions options = unpaced(0.0);
  options.speed = 10.0;
  options.max_lead = 0.5;
  SimRunner runner(simulation, options, sink);
  runner.on_stack_time(kEpochUs, 0);  // the stack is at the start
  for (int64_t wall = 0; wall <= 500'000; wall += 10'000) runner.advance(wall);
  // At most max_lead (plus one pace step) ahead of the stack, and a speed-0 tick announced it.
  EXPECT_LE(simulation.utime(), 500'000 + PaceConfig{}.max_step_us);
  EXPECT_GE(simulation.utime(), 400'000);
  EXPECT_EQ(sink.clocks.back().second, 0.0);
  // The stack catches up: time runs on.
  const int64_t held_at = simulation.utime();
  runner.on_stack_time(kEpochUs + held_at, 510'000);
  for (int64_t wall = 520'000; wall <= 700'000; wall += 10'000) runner.advance(wall);
  EXPECT_GT(simulation.utime(), held_at + 300'000);
}

namespace {

// The simulation run for two seconds, its files written into a new folder (returned).
std::string run_and_write_outputs(Simulation& simulation, Recorded& sink) {
  SimRunner runner(simulation, unpaced(2.0), sink);
  run_to_end(runner);
  char pattern[] = "/tmp/slamnav-sim-runner-XXXXXX";
  const std::string dir = std::string(mkdtemp(pattern)) + "/out";
  runner.write_outputs(dir);
  return dir;
}

}  // namespace

TEST(SimRunner, TheRunsFilesHoldTheTruthAndSimJsonSaysWhatHappened) {
  Simulation simulation(open_space(), circle_script(2.0));
  Recorded sink;
  const std::string dir = run_and_write_outputs(simulation, sink);
  const auto json = nlohmann::json::parse(std::ifstream(dir + "/sim.json"));
  EXPECT_EQ(json.at("world"), "open");
  EXPECT_DOUBLE_EQ(json.at("duration_s").get<double>(), 2.0);
  EXPECT_EQ(json.at("collisions").get<int>(), 0);
  EXPECT_EQ(json.at("wheel_slips").get<int>(), simulation.slips());
  EXPECT_DOUBLE_EQ(json.at("true_wheelbase_m").get<double>(), simulation.true_robot().wheelbase);
  ASSERT_EQ(json.at("true_circumferences_m").size(), 2u);
  std::ifstream truth(dir + "/ground_truth.txt");
  int lines = 0;
  for (std::string line; std::getline(truth, line);)
    lines += line.empty() || line[0] == '#' ? 0 : 1;
  EXPECT_EQ(lines, static_cast<int>(2.0 * simulation.config().physics_rate));
  EXPECT_TRUE(std::ifstream(dir + "/world.png").good());
  EXPECT_TRUE(std::ifstream(dir + "/spans.txt").good());
}

// With a walking person the run's files hold their track, a centre per truth sample, ending
// where they are when the run ends; a run without one writes none.
TEST(SimRunner, TheRunsFilesHoldTheWalkingPersonsTrack) {
  SimConfig config = circle_script(2.0);
  config.person.enabled = true;
  config.person.path = {3.0, -2.0, 3.0, 2.0};
  config.person.speed = 1.0;
  Simulation simulation(open_space(), config);
  Recorded sink;
  const std::string dir = run_and_write_outputs(simulation, sink);
  const auto track = slamnav::eval::read_trajectory(dir + "/person_track.txt");
  EXPECT_EQ(track.size(), sink.truths.size());
  ASSERT_TRUE(simulation.person());
  EXPECT_NEAR(track.front().pose.x, 3.0, 1e-9);
  EXPECT_NEAR(track.front().pose.y, -2.0, 0.05);
  // Two seconds at 1 m/s from (3, -2) towards (3, 2); the last sample within a truth period.
  EXPECT_NEAR(track.back().pose.y, 0.0, 0.05);
  EXPECT_LT((track.back().pose.translation() - simulation.person()->centre).norm(), 0.03);

  Simulation alone(open_space(), circle_script(2.0));
  Recorded quiet;
  EXPECT_FALSE(std::filesystem::exists(run_and_write_outputs(alone, quiet) + "/person_track.txt"));
}
