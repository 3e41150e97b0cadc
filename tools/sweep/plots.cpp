#include "plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "statistics.hpp"

namespace augplan::sweep {

namespace {

const cv::Scalar kBlack(0, 0, 0), kGrey(200, 200, 200), kBar(180, 120, 40), kBox(230, 200, 160);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// A "nice" step (1, 2 or 5 x 10^k) giving about `n` ticks over [lo, hi].
double nice_step(double lo, double hi, int n) {
  const double raw = (hi - lo) / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45, bool center = false) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, 1, &base);
  if (center) at.x -= sz.width / 2;
  cv::putText(img, s, at, kFont, scale, kBlack, 1, cv::LINE_AA);
}

// Axes, y ticks and group labels; returns the y-to-pixel map.
struct Frame {
  cv::Mat img;
  int left = 80, right = 30, top = 50, bottom = 0, plot_h = 360;
  double lo = 0, hi = 1;
  int slot = 0;
  std::size_t groups = 0;
  int y_px(double v) const { return top + static_cast<int>(std::lround((hi - v) / (hi - lo) * plot_h)); }
  int x_center(std::size_t g) const { return left + slot * static_cast<int>(g) + slot / 2; }
};

Frame make_frame(const Collected& c, const std::vector<Group>& groups, double lo, double hi, const std::string& title,
                 const std::string& y_label) {
  Frame f;
  f.groups = groups.size();
  f.slot = std::max(60, std::min(140, 900 / std::max<int>(1, static_cast<int>(groups.size()))));
  const int label_lines = std::max<int>(1, static_cast<int>(c.spec.grid.axes.size()));
  f.bottom = 30 + 18 * label_lines + 30;
  if (hi <= lo) hi = lo + 1;
  const double step = nice_step(lo, hi, 6);
  f.lo = std::floor(lo / step) * step;
  f.hi = std::ceil(hi / step) * step;
  const int w = f.left + f.slot * static_cast<int>(groups.size()) + f.right;
  f.img = cv::Mat(f.top + f.plot_h + f.bottom, std::max(w, 420), CV_8UC3, cv::Scalar(255, 255, 255));
  for (double y = f.lo; y <= f.hi + step * 1e-6; y += step) {
    const int py = f.y_px(y);
    cv::line(f.img, {f.left, py}, {w - f.right, py}, kGrey, 1);
    text(f.img, fmt(std::abs(y) < step * 1e-6 ? 0.0 : y), {8, py + 5});
  }
  cv::line(f.img, {f.left, f.top}, {f.left, f.top + f.plot_h}, kBlack, 1);
  cv::line(f.img, {f.left, f.top + f.plot_h}, {w - f.right, f.top + f.plot_h}, kBlack, 1);
  text(f.img, title, {f.left, 25}, 0.55);
  text(f.img, y_label, {8, f.top - 10});
  // Group labels: one line per swept key (its value), keys named at the left.
  for (std::size_t a = 0; a < c.spec.grid.axes.size(); ++a) {
    const int py = f.top + f.plot_h + 22 + 18 * static_cast<int>(a);
    std::string key = c.spec.grid.axes[a].key;
    if (key.size() > 12 && key.rfind('.') != std::string::npos) key = key.substr(key.rfind('.') + 1);  // the parameter
    if (key.size() > 12) key = key.substr(0, 11) + "~";
    text(f.img, key, {4, py}, 0.35);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      std::string v = groups[g].values[a];
      if (static_cast<int>(v.size()) * 8 > f.slot) v = v.substr(0, static_cast<std::size_t>(f.slot / 8 - 1)) + "~";
      text(f.img, v, {f.x_center(g), py}, 0.4, true);
    }
  }
  return f;
}

void write_png(const cv::Mat& img, const std::filesystem::path& png) {
  std::filesystem::create_directories(png.parent_path());
  if (!cv::imwrite(png.string(), img)) throw std::runtime_error("cannot write " + png.string());
}

double quantile(const std::vector<double>& sorted, double q) {
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < sorted.size() ? sorted[i] * (1 - f) + sorted[i + 1] * f : sorted[i];
}

}  // namespace

Bar bar_of(const std::vector<double>& v) {
  Bar b;
  b.n = v.size();
  b.rate = std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0 || x == 1.0; });
  if (b.rate) {
    const int k = static_cast<int>(std::count(v.begin(), v.end(), 1.0));
    const Interval w = wilson_interval(k, static_cast<int>(v.size()));
    b.value = static_cast<double>(k) / static_cast<double>(v.size());
    b.lo = w.lo;
    b.hi = w.hi;
  } else {
    const Stats s = stats_of(v);
    b.value = s.mean;
    b.lo = s.n > 1 ? s.mean - s.std : s.mean;
    b.hi = s.n > 1 ? s.mean + s.std : s.mean;
  }
  return b;
}

bool plot_bars(const Collected& c, const std::string& metric, const std::filesystem::path& png) {
  const std::vector<Group> groups = group_rows(c);
  double lo = 0, hi = 0;
  bool any = false, all_rates = true;
  for (const auto& g : groups) {
    const auto it = g.samples.find(metric);
    if (it == g.samples.end() || it->second.empty()) continue;
    const Bar b = bar_of(it->second);
    lo = std::min(lo, b.lo);
    hi = std::max(hi, b.hi);
    all_rates = all_rates && b.rate;
    any = true;
  }
  if (!any) return false;
  Frame f = make_frame(c, groups, lo, hi,
                       all_rates ? metric + " rate per group (error bars: 95 % Wilson score interval)"
                                 : "mean " + metric + " per group (error bars: +-1 std; 0/1 metrics: 95 % Wilson)",
                       metric);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto it = groups[g].samples.find(metric);
    if (it == groups[g].samples.end() || it->second.empty()) {
      text(f.img, "n/a", {f.x_center(g), f.y_px(0) - 4}, 0.4, true);
      continue;
    }
    const Bar b = bar_of(it->second);
    const int x = f.x_center(g), half = f.slot * 3 / 10;
    cv::rectangle(f.img, {x - half, f.y_px(std::max(0.0, b.value))}, {x + half, f.y_px(std::min(0.0, b.value))}, kBar,
                  cv::FILLED);
    if (b.hi > b.lo) {
      cv::line(f.img, {x, f.y_px(b.lo)}, {x, f.y_px(b.hi)}, kBlack, 1);
      for (double y : {b.lo, b.hi}) cv::line(f.img, {x - 6, f.y_px(y)}, {x + 6, f.y_px(y)}, kBlack, 1);
    }
    text(f.img, fmt(b.value) + " (n=" + std::to_string(b.n) + ")", {x, f.y_px(std::max(b.value, b.hi)) - 6}, 0.35,
         true);
  }
  write_png(f.img, png);
  return true;
}

bool plot_distribution(const Collected& c, const std::string& metric, const std::filesystem::path& png) {
  const std::vector<Group> groups = group_rows(c);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& g : groups) {
    const auto it = g.samples.find(metric);
    if (it == g.samples.end()) continue;
    for (double v : it->second) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) return false;
  const double pad = hi > lo ? 0.05 * (hi - lo) : 0.5;
  Frame f = make_frame(c, groups, lo - pad, hi + pad, "distribution of " + metric + " per group (box: quartiles)", metric);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto it = groups[g].samples.find(metric);
    if (it == groups[g].samples.end() || it->second.empty()) continue;
    std::vector<double> v = it->second;
    std::sort(v.begin(), v.end());
    const double q1 = quantile(v, 0.25), med = quantile(v, 0.5), q3 = quantile(v, 0.75);
    const double iqr = q3 - q1;
    double wlo = q1, whi = q3;
    for (double x : v) {
      if (x >= q1 - 1.5 * iqr) wlo = std::min(wlo, x);
      if (x <= q3 + 1.5 * iqr) whi = std::max(whi, x);
    }
    const int x = f.x_center(g), half = f.slot * 3 / 10;
    cv::line(f.img, {x, f.y_px(wlo)}, {x, f.y_px(whi)}, kBlack, 1);
    for (double y : {wlo, whi}) cv::line(f.img, {x - half / 2, f.y_px(y)}, {x + half / 2, f.y_px(y)}, kBlack, 1);
    cv::rectangle(f.img, {x - half, f.y_px(q3)}, {x + half, f.y_px(q1)}, kBox, cv::FILLED);
    cv::rectangle(f.img, {x - half, f.y_px(q3)}, {x + half, f.y_px(q1)}, kBlack, 1);
    cv::line(f.img, {x - half, f.y_px(med)}, {x + half, f.y_px(med)}, cv::Scalar(0, 0, 200), 2);
    for (double y : v)
      if (y < wlo || y > whi) cv::circle(f.img, {x, f.y_px(y)}, 3, kBlack, 1, cv::LINE_AA);
    text(f.img, "n=" + std::to_string(v.size()), {x, f.y_px(whi) - 6}, 0.35, true);
  }
  write_png(f.img, png);
  return true;
}

}  // namespace augplan::sweep
