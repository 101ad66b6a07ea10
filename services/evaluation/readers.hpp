#pragma once
// Readers of the real logs the project is measured on. Each reports bad lines with file and
// line number and skips them; a file that is not such a log at all throws ReadError.
#include <string>

#include "dataset.hpp"
#include "line_reader.hpp"

namespace slamnav::eval {

// CARMEN logs (.clf/.log, plain or .gz): FLASER, RLASER, ROBOTLASER1, ODOM, TRUEPOS, PARAM.
Dataset read_carmen(const std::string& path);
// RPLIDAR A1 SLAMbot logs: "left_ticks right_ticks t_ms" then 360 ranges in mm.
Dataset read_slambot(const std::string& path);
// BreezySLAM Hokuyo URG-04LX logs: "t_us x left_ticks right_ticks", 20 fields, 682 ranges.
Dataset read_breezyslam(const std::string& path);
// UTIAS MRCLAM: path of a RobotN_Odometry.dat(.gz); the robot's Measurement and Groundtruth
// files and the Landmark_Groundtruth and Barcodes files beside it are read too.
Dataset read_mrclam(const std::string& path);
// RPLIDAR C1 static scans (JSON: device -> [[range_m, angle_rad], ...]): one scan per device.
Dataset read_rplidar_c1(const std::string& path);
// An LCM log (lcm-logger): laser_scan_t on LIDAR_SCAN and wheel_odometry_t on WHEEL_ODOMETRY.
Dataset read_lcm_log(const std::string& path);

// Picks the reader by `format` ("auto": from the file name and its first lines).
Dataset read_dataset(const std::string& path, const std::string& format = "auto");
// The formats read_dataset accepts.
const char* dataset_formats();

}  // namespace slamnav::eval
