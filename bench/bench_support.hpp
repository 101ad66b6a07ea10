#pragma once
// Headline figures: every benchmark program reports its figures through report_figure, and
// scripts/bench prints them at the end as "NAME VALUE UNIT".
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace slamnav::bench {

// Appends "NAME VALUE UNIT" to the file named by $SLAMNAV_FIGURES (scripts/bench sets it)
// and prints it on stdout.
void report_figure(const std::string& name, double value, const std::string& unit);

// The sample at rank p * n of the sorted values (p = 0.5: the median), 0 for none.
double percentile(std::vector<double> values, double p);
inline double median(std::vector<double> values) { return percentile(std::move(values), 0.5); }

// Runs the registered Google Benchmarks with the console table and returns each one's
// real time per iteration in nanoseconds, by benchmark name.
std::map<std::string, double> run_benchmarks(int argc, char** argv);

}  // namespace slamnav::bench
