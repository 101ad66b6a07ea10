#include "slamnav/common/process_stats.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <fstream>

namespace slamnav {

int64_t process_cpu_us() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto us = [](const timeval& t) { return int64_t{t.tv_sec} * 1000000 + t.tv_usec; };
  return us(usage.ru_utime) + us(usage.ru_stime);
}

double resident_mb() {
  std::ifstream statm("/proc/self/statm");
  long total_pages = 0;
  long resident_pages = 0;
  if (!(statm >> total_pages >> resident_pages)) return 0.0;
  return static_cast<double>(resident_pages) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6;
}

double peak_resident_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1e3;  // ru_maxrss is in kB on Linux
}

int64_t monotonic_us() {
  using namespace std::chrono;
  return duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count();
}

int64_t wall_utime() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

CpuMeter::CpuMeter() : last_cpu_us_(process_cpu_us()), last_wall_us_(monotonic_us()) {}

double CpuMeter::sample() {
  const int64_t cpu = process_cpu_us();
  const int64_t wall = monotonic_us();
  const double pct = wall > last_wall_us_ ? 100.0 * static_cast<double>(cpu - last_cpu_us_) /
                                                static_cast<double>(wall - last_wall_us_)
                                          : 0.0;
  last_cpu_us_ = cpu;
  last_wall_us_ = wall;
  return pct;
}

}  // namespace slamnav
