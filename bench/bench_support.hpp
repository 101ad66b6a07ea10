#pragma once
// Headline figures: every benchmark program reports its figures through report_figure, and
// scripts/bench prints them at the end as "NAME VALUE UNIT".
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "slamnav/common/percentile.hpp"

namespace slamnav::bench {

// Appends "NAME VALUE UNIT" to the file named by $SLAMNAV_FIGURES (scripts/bench sets it)
// and prints it on stdout.
void report_figure(const std::string& name, double value, const std::string& unit);

using slamnav::median;
using slamnav::percentile;

// Runs the registered Google Benchmarks with the console table and returns each one's
// real time per iteration in nanoseconds, by benchmark name.
std::map<std::string, double> run_benchmarks(int argc, char** argv);

}  // namespace slamnav::bench
