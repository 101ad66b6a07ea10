#pragma once
// Conversions between the algorithms' plain structs and the LCM messages: the one place
// where a service's main turns one into the other.
#include "slamnav/common/laser_scan.hpp"
#include "slamnav/laser_scan_t.hpp"

namespace slamnav {

laser_scan_t to_message(const LaserScan& scan);
// Throws std::invalid_argument when the message's arrays disagree with nsamples.
LaserScan from_message(const laser_scan_t& msg);

}  // namespace slamnav
