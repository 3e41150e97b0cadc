#include "trajectory_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "layouts.hpp"

#ifdef AUGPLAN_COLLECT_HAS_MAPS
#include "augplan/maps/map_io.hpp"
#endif

namespace augplan::sweep {
namespace fs = std::filesystem;

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255), kGridLine(225, 225, 225);
constexpr char kHeader[] = "goal_id,t,x,y,z";
constexpr int kLeft = 60, kRight = 230, kTop = 40, kBottom = 45;  // margins, pixels
constexpr int kTarget = 900;                                       // longer side of the plot area, pixels

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The smallest 1, 2 or 5 x 10^k that is >= v.
double nice_ceil(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= v * (1 - 1e-9)) return m * p;
  return 10 * p;
}
// The largest 1, 2 or 5 x 10^k that is <= v.
double nice_floor(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {5.0, 2.0})
    if (m * p <= v * (1 + 1e-9)) return m * p;
  return p;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45, int align = -1) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, 1, &base);
  if (align == 0) at.x -= sz.width / 2;
  if (align == 1) at.x -= sz.width;
  cv::putText(img, s, at, kFont, scale, kBlack, 1, cv::LINE_AA);
}

bool starts_with_header(const fs::path& f) {
  std::ifstream in(f);
  std::string line;
  if (!std::getline(in, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line == kHeader;
}

// The map's slice as the plot's background, lightened so that the trajectories stand out.
struct Background {
  cv::Mat img;
  double x_min = 0, y_max = 0, ppm = 0;  // world m of the top-left corner; pixels per metre
};

Background map_background(const fs::path& file, double height) {
#ifdef AUGPLAN_COLLECT_HAS_MAPS
  const auto map = maps::load_map(file);
  const Eigen::AlignedBox3d box = map->bounds();
  if (box.isEmpty()) throw std::runtime_error(file.string() + ": the map is empty");
  const double vs = map->info().voxel_size;
  const double side = std::max(box.sizes().x(), box.sizes().y()) / vs;
  maps::SliceOptions o;
  o.height = height;
  o.pixels_per_voxel = std::clamp(static_cast<int>(std::lround(kTarget / std::max(1.0, side))), 1, 16);
  const maps::SliceImage s = maps::render_slice(*map, o);
  Background b;
  b.img = cv::Mat(s.height, s.width, CV_8UC3, const_cast<std::uint8_t*>(s.bgr.data())).clone();
  cv::addWeighted(b.img, 0.55, cv::Mat(b.img.size(), b.img.type(), kWhite), 0.45, 0, b.img);
  b.x_min = s.x_min;
  b.y_max = s.y_max;
  b.ppm = 1.0 / s.metres_per_pixel;
  return b;
#else
  (void)height;
  throw std::runtime_error("--map " + file.string() + ": augplan-collect was built without the maps family");
#endif
}

Background blank_background(const std::vector<CellTrajectory>& trajs) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const auto& t : trajs)
    for (const auto& p : t.points) {
      x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]);
      y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
    }
  const double margin = 0.05 * std::max({x1 - x0, y1 - y0, 1.0}) + 0.5;
  x0 -= margin, y0 -= margin, x1 += margin, y1 += margin;
  Background b;
  b.ppm = kTarget / std::max(x1 - x0, y1 - y0);
  b.x_min = x0;
  b.y_max = y1;
  b.img = cv::Mat(static_cast<int>(std::ceil((y1 - y0) * b.ppm)), static_cast<int>(std::ceil((x1 - x0) * b.ppm)),
                  CV_8UC3, kWhite);
  return b;
}

}  // namespace

std::array<std::uint8_t, 3> group_colour(std::size_t i) {
  // Tableau 10, as B, G, R.
  static const std::array<std::array<std::uint8_t, 3>, 10> kPalette{{{180, 119, 31}, {14, 127, 255}, {44, 160, 44},
                                                                     {40, 39, 214}, {189, 103, 148}, {75, 86, 140},
                                                                     {194, 119, 227}, {127, 127, 127}, {34, 189, 188},
                                                                     {207, 190, 23}}};
  return kPalette[i % kPalette.size()];
}

std::vector<CellTrajectory> read_trajectories(const Collected& c) {
  std::vector<CellTrajectory> out;
  for (const auto& cell : c.cells) {
    const std::string& status = c.cell_status.at(cell.index);
    const fs::path d = cell_dir(c.dir, cell.index);
    if (status == "missing" || !fs::is_directory(d)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(d))
      if (e.is_regular_file() && e.path().extension() == ".csv" && starts_with_header(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::ifstream in(f);
      std::string line;
      std::getline(in, line);
      std::map<int, std::size_t> at;  // goal_id -> index in out
      for (int n = 2; std::getline(in, line); ++n) {
        if (line.empty() || line == "\r") continue;
        std::istringstream ls(line);
        double v[5];
        char comma;
        bool ok = static_cast<bool>(ls >> v[0]);
        for (int k = 1; k < 5 && ok; ++k) ok = static_cast<bool>(ls >> comma >> v[k]) && comma == ',';
        if (!ok) throw std::runtime_error(f.string() + ":" + std::to_string(n) + ": expected goal_id,t,x,y,z, got '" + line + "'");
        const int goal = static_cast<int>(v[0]);
        auto [it, added] = at.emplace(goal, out.size());
        if (added) out.push_back(CellTrajectory{&cell, f, goal, {}});
        out[it->second].points.push_back({v[2], v[3], v[4]});
      }
    }
  }
  return out;
}

TrajectoryPlot plot_trajectories(const Collected& c, const TrajectoryPlotOptions& o, const fs::path& png) {
  const std::vector<CellTrajectory> trajs = read_trajectories(c);
  if (trajs.empty())
    throw std::runtime_error("no trajectory CSV (header " + std::string(kHeader) + ") in any cell folder of " + c.dir.string() +
                             " (set eval.planning's trajectory_file)");
  TrajectoryPlot plot;
  // Groups in grid order of the key's values.
  std::map<std::string, std::size_t> group_of;
  for (const auto& cell : c.cells) {
    const std::string v = cell_value(c, cell, o.group_key).value_or("(all)");
    if (group_of.emplace(v, plot.groups.size()).second) plot.groups.push_back(v);
  }
  plot.counts.assign(plot.groups.size(), 0);
  std::vector<double> z;
  for (const auto& t : trajs)
    for (const auto& p : t.points) z.push_back(p[2]);
  std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2), z.end());
  plot.slice_height = o.slice_height.value_or(z[z.size() / 2]);

  const Background bg = o.map_file ? map_background(*o.map_file, plot.slice_height) : blank_background(trajs);
  const int W = bg.img.cols, H = bg.img.rows;
  cv::Mat img(H + kTop + kBottom, W + kLeft + kRight, CV_8UC3, kWhite);
  bg.img.copyTo(img(cv::Rect(kLeft, kTop, W, H)));
  plot.width = img.cols;
  plot.height = img.rows;
  plot.pixels_per_metre = bg.ppm;
  plot.x0_px = kLeft - bg.x_min * bg.ppm;
  plot.y0_px = kTop + bg.y_max * bg.ppm;
  const auto px = [&](double x, double y) {
    const auto p = plot.pixel(x, y);
    return cv::Point(static_cast<int>(std::lround(p[0])), static_cast<int>(std::lround(p[1])));
  };

  // Ticks (and, without a map, grid lines) at least 70 pixels apart.
  const double x_min = bg.x_min, x_max = bg.x_min + W / bg.ppm, y_max = bg.y_max, y_min = bg.y_max - H / bg.ppm;
  const double step = nice_ceil(70.0 / bg.ppm);
  std::vector<double> xs, ys;
  for (double x = std::ceil(x_min / step) * step; x <= x_max + 1e-9; x += step) xs.push_back(std::abs(x) < 1e-9 ? 0.0 : x);
  for (double y = std::ceil(y_min / step) * step; y <= y_max + 1e-9; y += step) ys.push_back(std::abs(y) < 1e-9 ? 0.0 : y);
  if (!o.map_file) {
    for (double x : xs) cv::line(img, {px(x, 0).x, kTop}, {px(x, 0).x, kTop + H - 1}, kGridLine, 1);
    for (double y : ys) cv::line(img, {kLeft, px(0, y).y}, {kLeft + W - 1, px(0, y).y}, kGridLine, 1);
  }

  // Trajectories (clipped to the plot area), start circle, end cross.
  cv::Mat area = img(cv::Rect(kLeft, kTop, W, H));
  const cv::Point shift(-kLeft, -kTop);
  for (const auto& t : trajs) {
    const std::size_t g = group_of.at(cell_value(c, *t.cell, o.group_key).value_or("(all)"));
    ++plot.counts[g];
    const auto col = group_colour(g);
    const cv::Scalar colour(col[0], col[1], col[2]);
    std::vector<cv::Point> pts;
    for (const auto& p : t.points) pts.push_back(px(p[0], p[1]) + shift);
    if (pts.size() >= 2) cv::polylines(area, pts, false, colour, 3, cv::LINE_AA);
    cv::circle(area, pts.front(), 5, colour, cv::FILLED, cv::LINE_AA);
    cv::circle(area, pts.front(), 5, kBlack, 1, cv::LINE_AA);
    const cv::Point e = pts.back();
    cv::line(area, e + cv::Point(-5, -5), e + cv::Point(5, 5), kBlack, 2, cv::LINE_AA);
    cv::line(area, e + cv::Point(-5, 5), e + cv::Point(5, -5), kBlack, 2, cv::LINE_AA);
  }

  // Axes in metres.
  cv::rectangle(img, {kLeft - 1, kTop - 1}, {kLeft + W, kTop + H}, kBlack, 1);
  for (double x : xs) {
    const int cx = px(x, 0).x;
    cv::line(img, {cx, kTop + H}, {cx, kTop + H + 5}, kBlack, 1);
    text(img, fmt("%g", x), {cx, kTop + H + 20}, 0.4, 0);
  }
  for (double y : ys) {
    const int cy = px(0, y).y;
    cv::line(img, {kLeft - 5, cy}, {kLeft, cy}, kBlack, 1);
    text(img, fmt("%g", y), {kLeft - 8, cy + 5}, 0.4, 1);
  }
  text(img, "x [m]", {kLeft + W / 2, kTop + H + 38}, 0.45, 0);
  text(img, "y [m]", {6, kTop - 10}, 0.45);
  text(img, "trajectories (top view)", {kLeft, 25}, 0.5);

  // Scale bar: about a fifth of the plot width, bottom left inside the plot area.
  const double bar_m = nice_floor((x_max - x_min) / 5);
  const int bar_px = static_cast<int>(std::lround(bar_m * bg.ppm));
  const cv::Point b0(kLeft + 15, kTop + H - 15);
  cv::rectangle(img, b0 + cv::Point(-8, -28), b0 + cv::Point(bar_px + 8, 8), kWhite, cv::FILLED);
  cv::rectangle(img, {b0.x, b0.y - 4}, {b0.x + bar_px, b0.y}, kBlack, cv::FILLED);
  text(img, fmt("%g m", bar_m), {b0.x + bar_px / 2, b0.y - 10}, 0.45, 0);

  // Legend: one line per group, with the number of trajectories.
  text(img, o.group_key, {kLeft + W + 15, kTop + 12}, 0.5);
  for (std::size_t g = 0; g < plot.groups.size(); ++g) {
    const int y = kTop + 35 + 22 * static_cast<int>(g);
    const auto col = group_colour(g);
    cv::line(img, {kLeft + W + 15, y - 5}, {kLeft + W + 45, y - 5}, cv::Scalar(col[0], col[1], col[2]), 3, cv::LINE_AA);
    text(img, plot.groups[g] + " (" + std::to_string(plot.counts[g]) + ")", {kLeft + W + 52, y}, 0.45);
  }
  const int ly = kTop + 45 + 22 * static_cast<int>(plot.groups.size());
  text(img, "o start   x end", {kLeft + W + 15, ly}, 0.4);
  if (o.map_file) {
    text(img, "map " + o.map_file->filename().string(), {kLeft + W + 15, ly + 24}, 0.4);
    text(img, "ESDF slice at z = " + fmt("%.2f", plot.slice_height) + " m:", {kLeft + W + 15, ly + 42}, 0.4);
    text(img, "dark grey occupied, grey unknown,", {kLeft + W + 15, ly + 60}, 0.38);
    text(img, "blue..red: distance 0..max", {kLeft + W + 15, ly + 76}, 0.38);
  }

  fs::create_directories(png.parent_path());
  if (!cv::imwrite(png.string(), img)) throw std::runtime_error("cannot write " + png.string());
  return plot;
}

}  // namespace augplan::sweep
