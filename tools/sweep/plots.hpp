// augplan collect — PNG plots of grouped sweep results, drawn with OpenCV.
#pragma once

#include <filesystem>
#include <string>

#include "collect.hpp"

namespace augplan::sweep {

/// Bar chart of the mean of `metric` per group with ±1 std error bars. Returns false (and
/// writes nothing) when no group has a value of the metric.
bool plot_bars(const Collected& c, const std::string& metric, const std::filesystem::path& png);

/// Box plot of `metric` per group: box = quartiles, line = median, whiskers = the most extreme
/// values within 1.5 IQR, dots = values beyond. Returns false when no group has a value.
bool plot_distribution(const Collected& c, const std::string& metric, const std::filesystem::path& png);

}  // namespace augplan::sweep
