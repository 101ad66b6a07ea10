#include "clock_check.hpp"

#include <spdlog/spdlog.h>

namespace slamnav::mapper {

bool ClockCheck::on_scan(int64_t utime) {
  const std::optional<int64_t> before = last_;
  last_ = utime;
  if (!before) return false;
  const bool stuck = utime <= *before;
  not_forward_.push_back(stuck);
  not_forward_count_ += stuck ? 1 : 0;
  if (static_cast<int>(not_forward_.size()) > kWindow) {
    not_forward_count_ -= not_forward_.front() ? 1 : 0;
    not_forward_.pop_front();
  }
  const int steps = static_cast<int>(not_forward_.size());
  const bool was = broken_;
  if (!broken_)
    broken_ = 2 * not_forward_count_ > steps;
  else
    broken_ = 10 * not_forward_count_ > steps;
  if (broken_ == was) return false;
  if (broken_) {
    spdlog::warn(
        "the scans' clock is broken (most of the last scans not later than the one before): "
        "odometry steps are judged as at least {:g} s apart",
        kBrokenClockStepS);
  } else {
    spdlog::info("the scans' clock goes forward again: odometry steps judged by it");
  }
  return true;
}

}  // namespace slamnav::mapper
