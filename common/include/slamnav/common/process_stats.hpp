#pragma once
// CPU and memory of this process, for service_status_t.
#include <cstdint>

namespace slamnav {

// Process CPU time (user + system) in microseconds.
int64_t process_cpu_us();
// Resident set size in MB (0 when /proc is unavailable).
double resident_mb();
// Peak resident set size in MB.
double peak_resident_mb();
// Monotonic wall clock in microseconds (for measuring, never for algorithm time).
int64_t monotonic_us();
// Wall clock since the UNIX epoch in microseconds (LCM's utime convention).
int64_t wall_utime();

// CPU use between two calls of sample(), in percent of one core.
class CpuMeter {
 public:
  CpuMeter();
  double sample();

 private:
  int64_t last_cpu_us_;
  int64_t last_wall_us_;
};

}  // namespace slamnav
