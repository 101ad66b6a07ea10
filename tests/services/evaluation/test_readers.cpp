#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "evaluation/pose_graph.hpp"
#include "evaluation/readers.hpp"
#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/wheel_odometry_t.hpp"

using namespace slamnav::eval;

namespace {

std::string temp_dir() {
  char pattern[] = "/tmp/slamnav-readers-XXXXXX";
  return mkdtemp(pattern);
}

std::string write(const std::string& path, const std::string& text, bool gzip = false) {
  if (gzip) {
    gzFile f = gzopen(path.c_str(), "wb");
    gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
    gzclose(f);
  } else {
    std::ofstream(path) << text;
  }
  return path;
}

std::string flaser(int n, double range, double x, double t, const std::string& tail = " host 1") {
  std::string line = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) line += " " + std::to_string(range);
  line +=
      " " + std::to_string(x) + " 0 0 " + std::to_string(x) + " 0 0 " + std::to_string(t) + tail;
  return line + "\n";
}

std::string replace_first(std::string s, const std::string& from, const std::string& to) {
  return s.replace(s.find(from), from.size(), to);
}

bool has_problem(const Dataset& d, const std::string& line_marker, const std::string& text) {
  for (const auto& p : d.report.problems) {
    if (p.find(line_marker) != std::string::npos && p.find(text) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST(CarmenReader, ReadsFlaserWithPosesTimesAndBeamAngles) {
  const std::string dir = temp_dir();
  const std::string log = "# comment\nPARAM robot_frontlaser_offset 0.1 nohost 0\n" +
                          flaser(181, 2.0, 0.5, 100.25) + flaser(180, 3.0, 0.7, 100.75);
  const auto d = read_carmen(write(dir + "/a.log.gz", log, true));
  ASSERT_EQ(d.scan_count(), 2u);
  EXPECT_EQ(d.report.skipped, 0u);
  const auto& first = d.events[1].scan;  // odometry event first, then its scan
  ASSERT_EQ(first.size(), 181u);
  EXPECT_EQ(first.utime, 100'250'000);
  EXPECT_NEAR(first.angles.front(), -M_PI / 2, 1e-6);  // 181 beams: -90..+90 inclusive
  EXPECT_NEAR(first.angles.back(), M_PI / 2 - 0, 1e-5);
  EXPECT_DOUBLE_EQ(first.sensor_pose.x, 0.1);
  const auto& second = d.events[3].scan;
  EXPECT_NEAR(second.angles[1] - second.angles[0], M_PI / 180, 1e-6);  // 180 beams: 1 degree apart
  EXPECT_NEAR(second.angles.back(), M_PI / 2 - M_PI / 180, 1e-5);
  ASSERT_EQ(d.reference.size(), 2u);
  EXPECT_DOUBLE_EQ(d.reference[1].pose.x, 0.7);
  EXPECT_EQ(d.events[2].kind, Event::Kind::kOdometry);
  EXPECT_DOUBLE_EQ(d.events[2].odometry.pose.x, 0.7);
}

TEST(CarmenReader, FieldOfViewFromParamAndRobotLaser) {
  const std::string dir = temp_dir();
  // 5 beams from -1.5 rad every 0.75 rad, max 8 m; no remissions; laser pose (1.5, 1, 0),
  // robot pose (1, 1, 0); tv rv and three safety fields; timestamp, host, logger timestamp.
  std::string robot =
      "ROBOTLASER1 0 -1.5 3.0 0.75 8.0 0.01 0 5 1 2 9 3 4 0 1.5 1 0 1 1 0 0 0 0 0 0 5.5 host 5.5\n";
  const auto d = read_carmen(write(
      dir + "/b.log", "PARAM laser_front_laser_fov 90 h 0\n" + flaser(181, 1.0, 0, 1) + robot));
  ASSERT_EQ(d.scan_count(), 2u);
  EXPECT_NEAR(d.events[1].scan.angles.front(), -M_PI / 4, 1e-6);
  const auto& rl = d.events[3].scan;
  EXPECT_EQ(rl.size(), 4u) << "the 9 m beam is beyond max range 8";
  EXPECT_NEAR(rl.angles[0], -1.5, 1e-6);
  EXPECT_NEAR(rl.angles[1], -0.75, 1e-6);
  EXPECT_NEAR(rl.sensor_pose.x, 0.5, 1e-9) << "laser pose relative to the robot pose";
}

TEST(CarmenReader, BadLinesAreReportedWithLineNumbersAndSkipped) {
  const std::string dir = temp_dir();
  std::string log = flaser(180, 1.0, 0, 1);                              // 1: good
  log += "FLASER 180 1 2 3\n";                                           // 2: truncated
  log += replace_first(flaser(180, 1.0, 0, 2), " 1.000000", " 1.0abc");  // 3: non-numeric range
  log += replace_first(flaser(180, 1.0, 0, 3), " 1.000000", " nan");     // 4: NaN
  log += "FLASER -5 1 2\n";                                              // 5: bad count
  log += "ODOM 1 2 3 0 0 0 x host 1\n";                                  // 6: bad timestamp
  log += flaser(180, 1.0, 0, 4, "");                                     // 7: wrong field count
  log += flaser(180, 1.0, 0, 5);                                         // 8: good
  const auto d = read_carmen(write(dir + "/bad.log", log));
  EXPECT_EQ(d.scan_count(), 2u);
  EXPECT_EQ(d.report.skipped, 6u);
  EXPECT_TRUE(has_problem(d, "bad.log:2:", "expected 191 fields"));
  EXPECT_TRUE(has_problem(d, "bad.log:3:", "not a finite number"));
  EXPECT_TRUE(has_problem(d, "bad.log:4:", "not a finite number"));
  EXPECT_TRUE(has_problem(d, "bad.log:5:", "positive integer"));
  EXPECT_TRUE(has_problem(d, "bad.log:6:", "timestamp"));
  EXPECT_TRUE(has_problem(d, "bad.log:7:", "expected 191 fields"));
}

TEST(CarmenReader, AFileThatIsNotALogIsOneClearError) {
  const std::string dir = temp_dir();
  const auto path = write(dir + "/notes.txt", "hello world\nthis is text\n");
  try {
    read_dataset(path);
    FAIL();
  } catch (const ReadError& e) {
    EXPECT_NE(std::string(e.what()).find("notes.txt: not a log slamnav can read"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_carmen(path), ReadError);
  EXPECT_THROW(read_dataset(dir + "/missing.log"), ReadError);
}

TEST(CarmenReader, ADirectoryGivenAsALogIsSaidToBeOne) {
  const std::string dir = temp_dir();
  for (const char* format : {"auto", "carmen"}) {
    try {
      read_dataset(dir, format);
      FAIL() << "a directory was read as a log (" << format << ")";
    } catch (const ReadError& e) {
      EXPECT_NE(std::string(e.what()).find(dir + ": is a directory, not a log"), std::string::npos)
          << e.what();
    }
  }
}

TEST(SlambotReader, TicksBecomeOdometryAndACutLastLineIsSkipped) {
  const std::string dir = temp_dir();
  auto line = [](long l, long r, long t, int ray_mm) {
    std::string s = std::to_string(l) + " " + std::to_string(r) + " " + std::to_string(t);
    for (int deg = 0; deg < 360; ++deg) s += " " + std::to_string(deg == 90 ? ray_mm : 0);
    return s + "\n";
  };
  // One wheel turn on both sides: 1000/3 ticks, pi * 58.2 mm forward.
  std::string log = line(1000, 2000, 100, 1500) + line(1000 + 1000 / 3, 2000 + 1000 / 3, 200, 1500);
  log += line(0, 0, 300, 1500).substr(0, 40);  // cut off
  const auto d = read_slambot(write(dir + "/s.log", log));
  ASSERT_EQ(d.scan_count(), 2u);
  EXPECT_EQ(d.report.skipped, 1u);
  EXPECT_TRUE(has_problem(d, "s.log:3:", "cut off"));
  const auto& scan = d.events[1].scan;
  ASSERT_EQ(scan.size(), 1u);
  EXPECT_NEAR(scan.angles[0], -M_PI / 2, 1e-6) << "RPLIDAR degree 90 is to the right";
  EXPECT_FLOAT_EQ(scan.ranges[0], 1.5f);
  EXPECT_NEAR(d.events[2].odometry.pose.x, 333.0 / (1000.0 / 3.0) * M_PI * 0.0582, 1e-9);
  EXPECT_EQ(d.events[2].utime, 200'000);
}

std::string slambot_line(long left, long right, long t_ms) {
  std::string s = std::to_string(left) + " " + std::to_string(right) + " " + std::to_string(t_ms);
  for (int deg = 0; deg < 360; ++deg) s += deg == 90 ? " 1500" : " 0";
  return s + "\n";
}

TEST(SlambotReader, SixteenBitTicksAndClockAreUnwrapped) {
  const std::string dir = temp_dir();
  // Both wheels 100 ticks forward across the signed wrap; the clock 200 ms across its unsigned
  // wrap.
  const std::string log = slambot_line(32700, -32758, 65400) + slambot_line(-32736, -32658, 64);
  const auto d = read_slambot(write(dir + "/s.log", log));
  ASSERT_EQ(d.scan_count(), 2u);
  EXPECT_NEAR(d.events[2].odometry.pose.x - d.events[0].odometry.pose.x,
              100 / (1000.0 / 3.0) * M_PI * 0.0582, 1e-9);
  EXPECT_NEAR(d.events[2].odometry.pose.y, 0.0, 1e-9);
  EXPECT_EQ(d.events[2].utime - d.events[0].utime, 200'000);
}

TEST(SlambotReader, ACorruptLineThatJumpsAwayAndBackIsSkipped) {
  const std::string dir = temp_dir();
  const std::string log =
      slambot_line(100, 100, 1000) + slambot_line(-24, 22683, 65444) + slambot_line(110, 110, 1180);
  const auto d = read_slambot(write(dir + "/s.log", log));
  ASSERT_EQ(d.scan_count(), 2u);
  EXPECT_TRUE(has_problem(d, "s.log:2:", "corrupt record"));
  EXPECT_EQ(d.events[2].utime - d.events[0].utime, 180'000);
}

TEST(BreezyslamReader, RangesOverTwoHundredFortyDegreesWithoutTheRigsMargins) {
  const std::string dir = temp_dir();
  std::string line = "1000000 0 2000 2000";
  for (int i = 0; i < 20; ++i) line += " 0";
  // The authors' rig leaves 70 beams at each end unused, and the one next to the first margin.
  for (int i = 0; i < 682; ++i) line += i == 70 || i == 71 || i == 611 || i == 612 ? " 1000" : " 0";
  line += " 0\n";
  const auto d = read_breezyslam(write(dir + "/exp.dat", line + "12 0 1\n"));
  ASSERT_EQ(d.scan_count(), 1u);
  EXPECT_EQ(d.report.skipped, 1u);
  const auto& scan = d.events[1].scan;
  ASSERT_EQ(scan.size(), 2u);
  EXPECT_NEAR(scan.angles[0], (-120.0 + 240.0 * 71 / 681) * M_PI / 180, 1e-6);
  EXPECT_NEAR(scan.angles[1], (-120.0 + 240.0 * 611 / 681) * M_PI / 180, 1e-6);
  EXPECT_DOUBLE_EQ(scan.sensor_pose.x, 0.145) << "the laser sits 145 mm ahead of the axle";
  EXPECT_GT(scan.scan_duration, 0.0f);
}

// The fastest the odometry of a log moves between two of its scans (m/s); a step with no time
// between the scans counts as infinitely fast unless it does not move.
double fastest_odometry_step(const Dataset& d) {
  double fastest = 0.0;
  const Event* last = nullptr;
  for (const auto& e : d.events) {
    if (e.kind != Event::Kind::kOdometry) continue;
    if (last) {
      const double dt = static_cast<double>(e.utime - last->utime) * 1e-6;
      const double step =
          (e.odometry.pose.translation() - last->odometry.pose.translation()).norm();
      fastest = std::max(fastest, dt > 0.0 ? step / dt : (step > 1e-6 ? INFINITY : 0.0));
    }
    last = &e;
  }
  return fastest;
}

TEST(RealDatasets, WheelLogsNeverDriveFasterThanTheirRobots) {
  const std::string root = SLAMNAV_DATASETS;
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "no datasets at " << root;
  // A Dagu Rover 5 drives at most about 0.3 m/s. BreezySLAM's rover drives up to 1.6 m/s and its
  // clock jitters (56-150 ms between 100 ms scans): a step may look twice as fast, not 100 times.
  for (const char* log : {"data_24JUL14_14m", "data_6AUG14_16m", "data_1AUG14_30m"}) {
    const auto d = read_dataset(root + "/rplidar-a1-slambot/" + log + ".log.gz");
    EXPECT_LT(fastest_odometry_step(d), 0.5) << log;
    for (size_t i = 1; i < d.events.size(); ++i)
      ASSERT_GE(d.events[i].utime, d.events[i - 1].utime) << log << " event " << i;
  }
  for (const char* log : {"exp1", "exp2"}) {
    EXPECT_LT(fastest_odometry_step(read_dataset(root + "/hokuyo-breezyslam/" + log + ".dat.gz")),
              5.0)
        << log;
  }
}

TEST(RealDatasets, EveryShippedLogReads) {
  const std::string root = SLAMNAV_DATASETS;
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "no datasets at " << root;
  const auto intel = read_dataset(root + "/carmen-corrected/intel-corrected.log.gz");
  EXPECT_EQ(intel.scan_count(), 910u);
  EXPECT_EQ(intel.report.skipped, 0u);
  EXPECT_NEAR(intel.duration_s(), 2650.0, 10.0);
  EXPECT_EQ(intel.non_increasing_scan_steps(), 4u) << "Intel steps back in time 4 times";
  EXPECT_FALSE(intel.clock_broken());
  EXPECT_TRUE(read_dataset(root + "/carmen-corrected/orebro-corrected.log.gz").clock_broken())
      << "all-zero times";
  const auto cut = read_dataset(root + "/rplidar-a1-slambot/data_1AUG14_30m.log.gz");
  EXPECT_EQ(cut.scan_count(), 6304u);
  EXPECT_EQ(cut.report.skipped, 5u) << "the README's cut-off last line and four corrupt records";
  EXPECT_EQ(read_dataset(root + "/hokuyo-breezyslam/exp2.dat.gz").scan_count(), 641u);
  const auto mrclam = read_dataset(root + "/utias-mrclam6/Robot1_Odometry.dat.gz");
  EXPECT_EQ(mrclam.landmark_truth.size(), 15u);
  EXPECT_GT(mrclam.reference.size(), 1000u);
  size_t observations = 0;
  for (const auto& e : mrclam.events) {
    for (const auto& o : e.landmarks) {
      ++observations;
      EXPECT_GT(o.id, 5) << "robots are not landmarks";
    }
  }
  EXPECT_GT(observations, 100u);
  const auto c1 =
      read_dataset(root + "/rplidar-c1-static/kitchenette__scans_2025-09-04-16-43-09.json");
  EXPECT_GE(c1.scan_count(), 4u);
  const auto graph = read_g2o(root + "/posegraph-2d/intel.g2o.gz");
  EXPECT_EQ(graph.vertices.size(), 1728u);
  EXPECT_EQ(graph.edges.size(), 2512u);
}

TEST(G2oReader, EdgesWithInformationAndBadLines) {
  const std::string dir = temp_dir();
  const auto g = read_g2o(write(dir + "/g.g2o",
                                "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0.1\n"
                                "EDGE_SE2 0 1 1 0 0.1 10 0 0 20 0 30\nEDGE_SE2 0 1 1\n"));
  EXPECT_EQ(g.vertices.size(), 2u);
  ASSERT_EQ(g.edges.size(), 1u);
  EXPECT_DOUBLE_EQ(g.edges[0].information(1, 1), 20.0);
  EXPECT_DOUBLE_EQ(g.edges[0].information(2, 2), 30.0);
  EXPECT_EQ(g.report.skipped, 1u);
}

TEST(CarmenReader, KeepsTheLogsOrderWhenItsClockGoesBack) {
  const std::string dir = temp_dir();
  const auto d = read_dataset(write(
      dir + "/back.log",
      flaser(180, 1.0, 0.0, -0.4) + flaser(180, 1.0, 1.0, -0.9) + flaser(180, 1.0, 2.0, -1.3)));
  ASSERT_EQ(d.scan_count(), 3u);
  EXPECT_DOUBLE_EQ(d.reference[0].pose.x, 0.0) << "not re-sorted by time";
  EXPECT_DOUBLE_EQ(d.reference[2].pose.x, 2.0);
  EXPECT_EQ(d.non_increasing_scan_steps(), 2u);
  EXPECT_TRUE(d.clock_broken());
  ASSERT_EQ(d.report.warnings.size(), 1u);
  EXPECT_NE(d.report.warnings[0].find("cannot be matched by time"), std::string::npos)
      << d.report.warnings[0];
}

TEST(LcmLogReader, ANonFiniteOdometryIsSkippedAndADamagedEndIsReported) {
  const std::string path = temp_dir() + "/run.lcm";
  {
    lcm::LogFile log(path, "w");
    for (int i = 0; i < 3; ++i) {
      slamnav::wheel_odometry_t m{};
      m.utime = 1'000'000 * (i + 1);
      m.x = i == 1 ? NAN : 0.1 * i;
      slamnav::write_log_event(log, "WHEEL_ODOMETRY", m.utime, m, path);
    }
  }
  const auto whole = std::filesystem::file_size(path);
  {
    const Dataset d = read_lcm_log(path);
    ASSERT_EQ(d.events.size(), 2u);
    EXPECT_TRUE(has_problem(d, ":2", "non-finite pose"));
    EXPECT_TRUE(d.report.warnings.empty());
  }
  std::filesystem::resize_file(path, whole - 3);
  const Dataset d = read_lcm_log(path);
  EXPECT_EQ(d.events.size(), 1u);
  ASSERT_EQ(d.report.warnings.size(), 1u);
  EXPECT_NE(d.report.warnings[0].find("truncated or damaged"), std::string::npos);
}
