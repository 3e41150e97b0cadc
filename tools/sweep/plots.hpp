// augplan collect — PNG plots of grouped sweep results, drawn with OpenCV.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "collect.hpp"

namespace augplan::sweep {

/// A bar of plot_bars: for a 0/1 metric (success, collision) the rate with its 95 % Wilson score
/// interval [lo, hi]; for any other metric the mean with mean ± 1 std.
struct Bar {
  double value = 0, lo = 0, hi = 0;
  std::size_t n = 0;
  bool rate = false;
};
Bar bar_of(const std::vector<double>& samples);

/// Bar chart of `metric` per group (Bar: rates with Wilson intervals, other metrics mean ± 1
/// std). Returns false (and writes nothing) when no group has a value of the metric.
bool plot_bars(const Collected& c, const std::string& metric, const std::filesystem::path& png);

/// Box plot of `metric` per group: box = quartiles, line = median, whiskers = the most extreme
/// values within 1.5 IQR, dots = values beyond. Returns false when no group has a value.
bool plot_distribution(const Collected& c, const std::string& metric, const std::filesystem::path& png);

}  // namespace augplan::sweep
