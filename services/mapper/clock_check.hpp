#pragma once
// Whether the scans' clock tells the time between two scans. Some logs' clocks are broken: every
// stamp zero, or printed with six significant digits so that hundreds of scans share one
// (belgioioso, freiburg-campus, infinite-corridor and orebro in shared/). Then an odometry step
// judged against the time between its scans looks impossible, and a mapper that refuses such
// steps ends far worse than its odometry. Broken: more than half of the last kWindow steps
// between scans were not forward (so a clock that stands still is found at its first step:
// waiting for more let the first long steps be refused, and icp never recovered on orebro);
// working again once at most a tenth were. A working clock's rare repeats (intel: 4 of 910
// scans) stay far below that, but for a few scans when one comes first.
// From the stamps alone, so a replay at any speed gives the offline result.
#include <cstdint>
#include <deque>
#include <optional>

namespace slamnav::mapper {

// While the clock is broken, odometry steps are judged as at least this far apart: only a step
// no robot makes between two scans (a wrapped counter, a bad message) is refused.
constexpr double kBrokenClockStepS = 10.0;

class ClockCheck {
 public:
  static constexpr int kWindow = 100;

  // The next scan's stamp; true when the verdict changed with it (and then says so in the log).
  bool on_scan(int64_t utime);
  bool broken() const { return broken_; }

 private:
  std::deque<bool> not_forward_;  // the last kWindow steps: true where the stamp did not grow
  int not_forward_count_ = 0;
  std::optional<int64_t> last_;
  bool broken_ = false;
};

}  // namespace slamnav::mapper
